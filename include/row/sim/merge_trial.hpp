#pragma once
/// @file
/// @brief One discretionary lane change in the in-process world (Section 5): V_ego in L1 merges into log-normal
/// traffic in L2. The unit of the closed-loop tests, `row simulate` and the experiments.

#include <cstdint>
#include <vector>

#include "row/core/strategy.hpp"
#include "row/sim/world.hpp"

namespace row::sim {

struct MergeTrialSetup {
  Params params;
  StrategyKind strategy = StrategyKind::new_strategy;
  double flow_veh_h = 1200.0;
  ResponderKind responder = ResponderKind::probabilistic;
  double consent_probability = 1.0;
  double ego_speed_mps = 20.0;   ///< v_ego (Section 5.1)
  double lane_speed_mps = 20.0;  ///< v_L2 (Section 5.1)
  Duration step = std::chrono::milliseconds{100};
  Duration time_cap = std::chrono::seconds{300};  ///< a trial that has not merged by then ends uncompleted
};

struct MergeTrialResult {
  bool completed = false;
  double time_cost_s = 0.0;       ///< from the start to the target lane reached, or the cap
  MergeStats stats;
  Stage final_stage = Stage::longitudinal_adjustment;
  std::vector<Collision> collisions;
  std::vector<Violation> violations;  ///< right-of-way violations the referee saw
  std::uint64_t steps = 0;
  std::size_t vehicles = 0;
};

/// The ego's id in every trial.
inline constexpr const char* ego_id = "ego";

/// @brief Builds the world for `seed` (traffic from the seed's own stream) and runs it until the ego completes, a
/// collision happens, or the cap. Deterministic: same setup and seed, same result.
MergeTrialResult run_merge_trial(const MergeTrialSetup& setup, std::uint64_t seed);

/// @return the world run_merge_trial would run, before its first step (for tests and traces).
World make_merge_world(const MergeTrialSetup& setup, std::uint64_t seed);

}  // namespace row::sim
