#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace rotor::cli {

// Options every command shares.
struct CommonOptions {
  std::string out_dir = "out";  // --out
  bool quiet = false;           // --quiet
};

// Each command registers itself on the app and sets `action` to run when it is chosen; the
// action returns an exit code (exit_codes.hpp) and reports bad input by throwing InputError.
using Action = std::function<int()>;

void add_run_command(CLI::App& app, Action& action);
void add_plot_command(CLI::App& app, Action& action);
void add_report_command(CLI::App& app, Action& action);
void add_study_command(CLI::App& app, Action& action);
void add_check_command(CLI::App& app, Action& action);
void add_new_command(CLI::App& app, Action& action);
void add_schema_command(CLI::App& app, Action& action);

}  // namespace rotor::cli
