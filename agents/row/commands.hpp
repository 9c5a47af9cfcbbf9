#pragma once
// Each subcommand of `row` registers itself on the CLI11 app and runs from its callback. The exit code of the process
// is what the callback stores in `exit_code`.
#include <CLI/CLI.hpp>

namespace row::cli {

struct Context {
  int exit_code = 0;
};

void add_areas(CLI::App& app, Context& context);
void add_simulate(CLI::App& app, Context& context);
void add_vehicle(CLI::App& app, Context& context);
void add_fleet(CLI::App& app, Context& context);
void add_scenario(CLI::App& app, Context& context);
void add_trace(CLI::App& app, Context& context);
void add_security(CLI::App& app, Context& context);
void add_experiment(CLI::App& app, Context& context);
/// `row experiment calibrate`, registered by add_experiment on its subcommand.
void add_calibrate(CLI::App& experiment, Context& context);
void add_conform(CLI::App& app, Context& context);
void add_bench(CLI::App& app, Context& context);

}  // namespace row::cli
