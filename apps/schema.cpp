// `nspg schema RECORD`: the JSON Schema of one of the files' records (io/schema.hpp);
// scripts/update_schemas.py writes them into docs/*.schema.json.

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "nspg/io/schema.hpp"

namespace nspg::cli {

void addSchemaCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "schema", "Print the JSON Schema of a record of the file formats (docs/*.schema.json)");
  auto record = std::make_shared<std::string>();
  cmd->add_option("record", *record, "parameters, parameters-result, contact or contact-result")
      ->required()
      ->check(CLI::IsMember(schema::records()));
  cmd->callback([record]() { std::cout << schema::jsonSchema(*record) << "\n"; });
}

}  // namespace nspg::cli
