// row: negotiated right-of-way for lane changes. `row --help` lists the subcommands.
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"

namespace {

/// @return "row fleet" for `row fleet ...`: the subcommands the parser had entered.
std::string command_of(const CLI::App& app) {
  std::string name = "row";
  const CLI::App* at = &app;
  while (at != nullptr) {
    const auto entered = at->get_subcommands();
    at = entered.empty() ? nullptr : entered.front();
    if (at != nullptr) name += " " + at->get_name();
  }
  return name;
}

/// Prints a usage error as one line on stderr: "row fleet: --step-bound: 'nan' is not ... (row fleet --help)".
void print_usage_error(const CLI::App& app, const CLI::ParseError& e) {
  std::string reason = e.what();
  for (auto& c : reason) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  const std::string command = command_of(app);
  std::cerr << command << ": " << reason << " (" << command << " --help)\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"row: negotiation-based right-of-way assignment for lane changes (Zhao et al.)"};
  app.require_subcommand(1);
  // Subcommands added below inherit this footer unless they set their own.
  app.footer(
      "Exit codes (docs/fleet.md): 0 ok, 1 a collision or a failed check, 2 a usage error (one line on stderr) "
      "or a bad scenario or set-up, 3 the run failed, 4 interrupted, 5 expectations not met.");
  row::cli::Context context;
  row::cli::add_areas(app, context);
  row::cli::add_simulate(app, context);
  row::cli::add_scenario(app, context);
  row::cli::add_vehicle(app, context);
  row::cli::add_fleet(app, context);
  row::cli::add_trace(app, context);
  row::cli::add_security(app, context);
  row::cli::add_experiment(app, context);
  row::cli::add_conform(app, context);
  row::cli::add_bench(app, context);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --help-all, --version
    print_usage_error(app, e);
    return row::cli::to_int(row::cli::ExitCode::usage);
  }
  return context.exit_code;
}
