#pragma once
/// @file
/// @brief The efficiency experiments of Section 5 (Fig 9: mean time cost against flow; Fig 10: success rate within
/// a time budget), run on the in-process world with the same strategy, responder and protocol objects as the
/// vehicle processes (row::sim::run_merge_trial).
///
/// A point is a strategy arm (RSS, or the new strategy with a consent probability) at a flow. Its trials are seeded
/// by (base seed, point key, trial index), the key naming the arm and the flow, so Fig 9 and Fig 10 share the
/// trials of a point they both use, and `row experiment trial-scenario` can write any one trial as a scenario.

#include <cstdint>
#include <string>
#include <vector>

#include "row/experiment/runner.hpp"
#include "row/experiment/statistics.hpp"
#include "row/sim/merge_trial.hpp"

namespace row::experiment {

/// A strategy with the target lane's consent probability (ignored by RSS, which never asks).
struct StrategyArm {
  StrategyKind strategy = StrategyKind::new_strategy;
  double consent_probability = 0.0;
};
/// @return "rss" or "new p=0.25" (for progress lines).
std::string label(const StrategyArm& arm);

/// The paper's arms (Fig 9, Fig 10): RSS, then the new strategy at consent probabilities 0, 0.25, 0.5, 0.75, 1.
std::vector<StrategyArm> paper_arms();

struct LaneChangePoint {
  StrategyArm arm;
  double flow_veh_h = 1200.0;
};

/// @return the point's seed identity: strategy, consent probability in hundredths, and flow in veh/h packed into
/// one number (distinct for every arm and flow the experiments use).
std::uint64_t point_key(const LaneChangePoint& point) noexcept;

/// @return the setup of one trial of `point`: `base` with the point's strategy, consent probability and flow.
sim::MergeTrialSetup trial_setup(const sim::MergeTrialSetup& base, const LaneChangePoint& point);

/// @return the seed of trial `index` of `point` in an experiment seeded `seed`.
std::uint64_t lane_change_trial_seed(std::uint64_t seed, const LaneChangePoint& point, std::uint64_t index) noexcept;

/// @return the outcome of one trial, as the statistics see it.
TrialOutcome outcome_of(const sim::MergeTrialResult& result) noexcept;

struct LaneChangeResults {
  std::vector<LaneChangePoint> points;
  std::size_t trials = 0;
  std::vector<TrialOutcome> outcomes;  ///< outcomes[point * trials + trial]
  /// @return the trials of point `i`.
  std::vector<TrialOutcome> of(std::size_t i) const;
  /// @return the index of (arm, flow), or points.size() when absent.
  std::size_t find(const StrategyArm& arm, double flow_veh_h) const noexcept;
};

/// @brief Runs `trials` trials of every point. Deterministic for a seed whatever `options.threads`.
/// `options.point_keys` is set from the points.
LaneChangeResults run_lane_change(const sim::MergeTrialSetup& base, const std::vector<LaneChangePoint>& points,
                                  std::size_t trials, RunnerOptions options);

/// @return every arm at every flow, arms outer.
std::vector<LaneChangePoint> grid(const std::vector<StrategyArm>& arms, const std::vector<double>& flows);

}  // namespace row::experiment
