// row simulate: one lane change in the in-process world, with a readable summary.
#include <iomanip>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "option_checks.hpp"
#include "row/sim/merge_trial.hpp"

namespace row::cli {

void add_simulate(CLI::App& app, Context& context) {
  struct Options {
    std::string strategy = "new";
    std::string responder = "probabilistic";
    double flow = 1200.0;
    double consent = 0.5;
    std::uint64_t seed = 1;
    double cap_s = 300.0;
    int trials = 1;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run single-merge trials in the in-process world (Fig 2 scene)");
  cmd->add_option("--strategy", o->strategy, "new or rss")->check(CLI::IsMember({"new", "rss"}))->capture_default_str();
  cmd->add_option("--responder", o->responder, "target-lane vehicles: rational, probabilistic or human")
      ->check(CLI::IsMember({"rational", "probabilistic", "human"}))
      ->capture_default_str();
  cmd->add_option("--flow", o->flow, "target-lane flow, veh/h")->check(finite_in(50.0, 3000.0))->capture_default_str();
  cmd->add_option("--consent", o->consent, "consent probability of target-lane vehicles")
      ->check(finite_in(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the first trial")->capture_default_str()->transform(unsigned_decimal());
  cmd->add_option("--cap", o->cap_s, "time cap of a trial, s")->check(finite_in(1.0, 3600.0))->capture_default_str();
  cmd->add_option("--trials", o->trials, "number of trials (seeds seed, seed+1, ...)")
      ->transform(integer_in(1, 100000))
      ->capture_default_str();
  cmd->callback([o, &context] {
    sim::MergeTrialSetup s;
    s.strategy = o->strategy == "rss" ? StrategyKind::rss : StrategyKind::new_strategy;
    const std::map<std::string, ResponderKind> responders{{"rational", ResponderKind::rational},
                                                          {"probabilistic", ResponderKind::probabilistic},
                                                          {"human", ResponderKind::human}};
    s.responder = responders.at(o->responder);
    s.flow_veh_h = o->flow;
    s.consent_probability = o->consent;
    s.time_cap = from_seconds(o->cap_s);
    int completed = 0, collided = 0, violations = 0;
    double total_time = 0.0;
    std::cout << "seed        outcome     time_s  requests consented rejected timed_out returns vehicles\n";
    for (int i = 0; i < o->trials; ++i) {
      const std::uint64_t seed = o->seed + static_cast<std::uint64_t>(i);
      const auto r = sim::run_merge_trial(s, seed);
      const char* outcome = !r.collisions.empty() ? "COLLISION" : (r.completed ? "completed" : "capped");
      completed += r.completed ? 1 : 0;
      collided += r.collisions.empty() ? 0 : 1;
      total_time += r.time_cost_s;
      std::cout << std::left << std::setw(12) << seed << std::setw(10) << outcome << std::right << std::fixed
                << std::setprecision(1) << std::setw(8) << r.time_cost_s << std::setw(10) << r.stats.requests_sent
                << std::setw(10) << r.stats.consented << std::setw(9) << r.stats.rejected << std::setw(10)
                << r.stats.timed_out() << std::setw(8) << r.stats.returns << std::setw(9) << r.vehicles << '\n';
      for (const auto& v : r.violations) {
        std::cout << "  violation at " << to_seconds(v.at) << " s: " << v.vehicle << " " << to_string(v.kind) << " of "
                  << v.against << " (" << v.detail << ")\n";
      }
      violations += static_cast<int>(r.violations.size());
      for (const auto& c : r.collisions) {
        std::cout << "  collision at " << to_seconds(c.at) << " s: " << c.rear << " hit " << c.front << '\n';
      }
    }
    std::cout << "strategy " << o->strategy << ", flow " << o->flow << " veh/h, " << o->responder << " responders (p "
              << std::defaultfloat << std::setprecision(3) << o->consent << std::fixed << std::setprecision(1)
              << "): " << completed << "/" << o->trials << " completed, mean time " << std::setprecision(1)
              << total_time / o->trials << " s, " << collided << " collisions, " << violations
              << " right-of-way violations\n";
    context.exit_code = collided > 0 ? 1 : 0;
  });
}

}  // namespace row::cli
