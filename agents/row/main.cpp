// row: negotiated right-of-way for lane changes. `row --help` lists the subcommands.
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"row: negotiation-based right-of-way assignment for lane changes (Zhao et al.)"};
  app.require_subcommand(1);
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
    return app.exit(e);
  }
  return context.exit_code;
}
