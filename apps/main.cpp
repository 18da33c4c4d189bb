#include <exception>
#include <iostream>

#include "commands.hpp"
#include "nspg/core/cancellation.hpp"
#include "nspg/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"nspg: null-space posture generator for legged and humanoid robots"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "nspg " NSPG_VERSION);
  nspg::cli::addRobotCommand(app);
  nspg::cli::addProjectCommand(app);
  nspg::cli::addCheckCommand(app);
  nspg::cli::addGenerateCommand(app);
  nspg::cli::addRunCommand(app);
  nspg::cli::addPlanCommand(app);
  nspg::cli::addViewCommand(app);
  nspg::cli::addSchemaCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {  // a command's own status (1: infeasible)
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every usage error is bad input: 2 (docs/cli.md).
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const nspg::Cancelled& e) {
    std::cerr << "nspg: " << e.what() << ": nothing written\n";
    return e.signal() > 0 ? 128 + e.signal() : 130;
  } catch (const nspg::Error& e) {
    std::cerr << "nspg: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "nspg: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
