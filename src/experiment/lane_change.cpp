#include "row/experiment/lane_change.hpp"

#include <cmath>
#include <cstdio>

namespace row::experiment {

std::string label(const StrategyArm& arm) {
  if (arm.strategy == StrategyKind::rss) return "rss";
  char buf[32];
  std::snprintf(buf, sizeof buf, "new p=%g", arm.consent_probability);
  return buf;
}

std::vector<StrategyArm> paper_arms() {
  std::vector<StrategyArm> arms{{StrategyKind::rss, 0.0}};
  for (const double p : {0.0, 0.25, 0.5, 0.75, 1.0}) arms.push_back({StrategyKind::new_strategy, p});
  return arms;
}

std::uint64_t point_key(const LaneChangePoint& point) noexcept {
  const auto strategy = static_cast<std::uint64_t>(point.arm.strategy);
  const auto consent = static_cast<std::uint64_t>(std::llround(point.arm.consent_probability * 100.0));
  const auto flow = static_cast<std::uint64_t>(std::llround(point.flow_veh_h));
  return (strategy << 48U) | (consent << 32U) | flow;
}

sim::MergeTrialSetup trial_setup(const sim::MergeTrialSetup& base, const LaneChangePoint& point) {
  sim::MergeTrialSetup s = base;
  s.strategy = point.arm.strategy;
  s.consent_probability = point.arm.strategy == StrategyKind::rss ? 0.0 : point.arm.consent_probability;
  s.flow_veh_h = point.flow_veh_h;
  return s;
}

std::uint64_t lane_change_trial_seed(std::uint64_t seed, const LaneChangePoint& point, std::uint64_t index) noexcept {
  return trial_seed(seed, point_key(point), index);
}

TrialOutcome outcome_of(const sim::MergeTrialResult& r) noexcept {
  TrialOutcome o;
  o.completed = r.completed;
  o.time_s = r.time_cost_s;
  o.collided = !r.collisions.empty();
  return o;
}

std::vector<TrialOutcome> LaneChangeResults::of(std::size_t i) const {
  const auto first = outcomes.begin() + static_cast<std::ptrdiff_t>(i * trials);
  return {first, first + static_cast<std::ptrdiff_t>(trials)};
}

std::size_t LaneChangeResults::find(const StrategyArm& arm, double flow_veh_h) const noexcept {
  const std::uint64_t key = point_key({arm, flow_veh_h});
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (point_key(points[i]) == key) return i;
  }
  return points.size();
}

LaneChangeResults run_lane_change(const sim::MergeTrialSetup& base, const std::vector<LaneChangePoint>& points,
                                  std::size_t trials, RunnerOptions options) {
  LaneChangeResults r;
  r.points = points;
  r.trials = trials;
  std::vector<sim::MergeTrialSetup> setups;
  options.point_keys.clear();
  for (const auto& p : points) {
    setups.push_back(trial_setup(base, p));
    options.point_keys.push_back(point_key(p));
  }
  r.outcomes =
      run_trials<TrialOutcome>(points.size(), trials, options, [&](std::size_t point, std::size_t, std::uint64_t seed) {
        return outcome_of(sim::run_merge_trial(setups[point], seed));
      });
  return r;
}

std::vector<LaneChangePoint> grid(const std::vector<StrategyArm>& arms, const std::vector<double>& flows) {
  std::vector<LaneChangePoint> out;
  for (const auto& a : arms) {
    for (const double f : flows) out.push_back({a, f});
  }
  return out;
}

}  // namespace row::experiment
