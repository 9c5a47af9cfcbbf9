// row scenario check FILE: parse and check a scenario, report problems as file:line:column: message.
#include <iostream>

#include "commands.hpp"
#include "row/scenario/scenario.hpp"

namespace row::cli {

void add_scenario(CLI::App& app, Context& context) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto show_default = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("scenario", "Scenario files");
  CLI::App* check = cmd->add_subcommand("check", "Check scenario files; problems as file:line:column: message");
  check->add_option("files", *files, "scenario files")->required();
  CLI::App* show = cmd->add_subcommand("default", "Print the built-in default scenario");
  cmd->require_subcommand(1);
  (void)show_default;
  check->callback([files, &context] {
    context.exit_code = 0;
    for (const auto& f : *files) {
      auto loaded = scenario::load(f);
      if (auto* problems = std::get_if<std::vector<scenario::Problem>>(&loaded)) {
        for (const auto& p : *problems) std::cerr << to_string(p) << '\n';
        context.exit_code = 1;
        continue;
      }
      const auto& plan = std::get<scenario::Plan>(loaded);
      std::size_t merging = 0;
      for (const auto& v : plan.vehicles) merging += v.setup.role == Role::merging;
      std::cout << f << ": ok: " << plan.vehicles.size() << " vehicles (" << merging << " merging), vendor "
                << plan.vendor << ", " << to_seconds(plan.until) << " s\n";
    }
  });
  show->callback([] { std::cout << scenario::default_scenario_text(); });
}

}  // namespace row::cli
