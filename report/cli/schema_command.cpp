// `rotor schema case`: the case file's JSON Schema (io/case_schema.hpp) on stdout, for editors
// that check TOML against JSON Schema (Taplo / Even Better TOML) and for CI.
#include <fmt/format.h>

#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "rotor/io/case_schema.hpp"

namespace rotor::cli {

void add_schema_command(CLI::App& app, Action& action) {
  auto kind = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "schema",
      "Print a JSON Schema (draft 2020-12) on stdout. 'case': the case file's tables and keys, "
      "generated from the reader's own key tables (an unknown key fails it as it fails `rotor "
      "run`; values are checked by `rotor check`).");
  command->add_option("kind", *kind, "What the schema describes: case")
      ->required()
      ->check(CLI::IsMember({"case"}));
  command->callback([kind, &action] {
    action = [] {
      fmt::print("{}", case_file_schema());
      return static_cast<int>(kSuccess);
    };
  });
}

}  // namespace rotor::cli
