// `rotor check CASE.toml`: read and validate a case exactly as `rotor run` does (load_case, the
// one reader), without solving or writing anything.
#include <fmt/format.h>

#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "rotor/io/case_file.hpp"

namespace rotor::cli {
namespace {

struct CheckOptions {
  std::string case_path;
  bool quiet = false;
};

int check(const CheckOptions& options) {
  const Case c = load_case(options.case_path);  // throws InputError: the message of `run`
  if (!options.quiet)
    fmt::print("{}: valid case '{}'; nothing solved\n", options.case_path, c.name);
  return kSuccess;
}

}  // namespace

void add_check_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command = app.add_subcommand(
      "check",
      "Read and validate a case file without solving it: exit 0 when it is valid, 2 with the "
      "message `rotor run` would give (file:line:column) when it is not. Writes nothing.");
  command->add_option("case", options->case_path, "Case file (TOML), see docs/case-file.md")
      ->required();
  command->add_flag("-q,--quiet", options->quiet, "Print nothing but errors");
  command->callback([options, &action] { action = [options] { return check(*options); }; });
}

}  // namespace rotor::cli
