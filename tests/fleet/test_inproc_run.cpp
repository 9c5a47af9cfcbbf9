// A plan run in-process: every step is whole (every vehicle's state in it) and the run is deterministic.
#include <gtest/gtest.h>

#include "row/fleet/inproc_run.hpp"
#include "row/protocol/message_text.hpp"

namespace row::fleet {
namespace {

scenario::Plan default_plan(double until_s) {
  scenario::Overrides o;
  o.until_s = until_s;
  o.vendor = "inproc";
  auto loaded = scenario::parse(scenario::default_scenario_text(), "<built-in>", o);
  return std::get<scenario::Plan>(loaded);
}

std::vector<std::string> run_text(const scenario::Plan& plan) {
  std::vector<std::string> lines;
  run_inproc(plan, [&](Step k, const std::vector<Message>& messages) {
    std::size_t states = 0;
    for (const auto& m : messages) {
      states += std::holds_alternative<VehicleState>(m);
      lines.push_back(std::to_string(k) + " " + to_text(m));
    }
    EXPECT_EQ(states, plan.vehicles.size()) << "step " << k;
  });
  return lines;
}

TEST(InprocRun, EveryStepHoldsEveryVehiclesStateAndTheRunRepeats) {
  const auto plan = default_plan(30.0);
  const auto a = run_text(plan);
  const auto b = run_text(plan);
  EXPECT_EQ(a, b);
  EXPECT_GT(a.size(), 300U * plan.vehicles.size());
}

TEST(InprocRun, TheDefaultSceneMerges) {
  const auto plan = default_plan(60.0);
  bool completed = false;
  run_inproc(plan, [&](Step, const std::vector<Message>& messages) {
    for (const auto& m : messages) {
      if (const auto* s = std::get_if<MergeStatus>(&m); s && s->vehicle == "ego" && s->phase == MergePhase::completed) {
        completed = true;
      }
    }
  });
  EXPECT_TRUE(completed);
}

}  // namespace
}  // namespace row::fleet
