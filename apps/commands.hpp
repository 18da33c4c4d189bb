#pragma once
// The `nspg` subcommands: each file adds one to the CLI11 app.

#include <CLI/CLI.hpp>

namespace nspg::cli {

void addRobotCommand(CLI::App& app);
void addProjectCommand(CLI::App& app);
void addCheckCommand(CLI::App& app);
void addGenerateCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addPlanCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
void addSchemaCommand(CLI::App& app);

}  // namespace nspg::cli
