#pragma once
/// @file
/// @brief One negotiation-failure trial (Section 6.3, Table 2): the lane change of Section 5 (run_merge_trial's
/// world), but every target-lane vehicle carries the fault of Section 6.2.1 — once the vehicle ahead of it starts
/// moving into its lane it waits `accel_start_s`, then accelerates at `accel_mps2` up to 30 m/s, whatever it
/// answered. Only the one the ego merges in front of (its f2) ever sees that trigger.
///
/// @verbatim
///   L2   <- l2 ......  [ego moving in] ...... f2 (faulty: accelerates accel_start_s after the move starts)
///   L1            ego -----------^
/// @endverbatim
///
/// The trial ends at the first outcome after the ego's first lateral move:
///   State 1 completed: the ego reached L2 (6.2.1 ii, or the fault came too late to matter);
///   State 2 returned: the ego abandoned the move (6.2.1 i / iii) and is back in L1 without a collision;
///   State 3 collision: any collision, during the move or during the way back.
/// A trial in which the ego never started a move within the cap is `no_merge` (State 0) and has no State.
///
/// @code
///   FailureTrialSetup s;
///   s.strategy = StrategyKind::rss;
///   s.flow_veh_h = 600.0;
///   draw_failure(s, seed);                 // f2 speed, acceleration start and acceleration from the seed
///   const FailureTrialResult r = run_failure_trial(s, seed);
/// @endcode

#include <cstdint>
#include <vector>

#include "row/sim/merge_trial.hpp"

namespace row::sim {

struct FailureTrialSetup {
  Params params;
  StrategyKind strategy = StrategyKind::new_strategy;
  double flow_veh_h = 1200.0;
  Duration step = std::chrono::milliseconds{100};
  Duration time_cap = std::chrono::seconds{300};  ///< no lateral move by then: no_merge
  /// How the target lane answers requests. Default: human-like with consent probability 1 — it never sends a
  /// message and shows its consent by its motion, so the ego merges on acquiescence (Section 6.3).
  ResponderKind responder = ResponderKind::human;
  double consent_probability = 1.0;
  double ego_speed_mps = 20.0;  ///< v_ego (Section 5.1)
  // The fault (Section 6.3): drawn per trial by draw_failure, or set by hand.
  double f2_speed_mps = 20.0;  ///< the target lane's speed, so f2's initial speed ([10, 25] m/s)
  double accel_start_s = 0.0;  ///< after the ego's move starts ([0, 4] s)
  double accel_mps2 = 2.0;     ///< f2's wrong acceleration ([0, 2] m/s^2), up to up_to_speed_mps
  double up_to_speed_mps = 30.0;
  ChannelFaults channel_faults;
};

/// The ranges of Section 6.3 the fault is drawn from (uniform).
struct FailureRanges {
  double f2_speed_min_mps = 10.0, f2_speed_max_mps = 25.0;
  double accel_start_min_s = 0.0, accel_start_max_s = 4.0;
  double accel_min_mps2 = 0.0, accel_max_mps2 = 2.0;
};

/// @brief Draws f2_speed_mps, accel_start_s and accel_mps2 (in that order, uniform in `ranges`) from the trial
/// seed's own stream, independent of the traffic's stream (which is Rng(seed)'s first split).
void draw_failure(FailureTrialSetup& setup, std::uint64_t seed, const FailureRanges& ranges = {});

enum class FailureState : std::uint8_t { no_merge = 0, completed = 1, returned = 2, collision = 3 };
const char* to_string(FailureState s) noexcept;

struct FailureTrialResult {
  FailureState state = FailureState::no_merge;
  double time_cost_s = 0.0;  ///< from the start to the outcome (or the cap, for no_merge)
  MergeStats stats;
  std::vector<Collision> collisions;
  std::vector<Violation> violations;
  std::uint64_t steps = 0;
  std::size_t vehicles = 0;
};

/// @return the Section 5 setup of the failure trial's world (lane speed = f2_speed_mps, the responders, the cap).
MergeTrialSetup merge_setup_of(const FailureTrialSetup& setup);

/// @return the vehicles of the trial: merge_trial_vehicles(merge_setup_of(setup), seed) with every target-lane
/// vehicle given FaultKind::accelerate_after_consent with the setup's fault parameters.
std::vector<SeededVehicle> failure_trial_vehicles(const FailureTrialSetup& setup, std::uint64_t seed);

/// @brief Runs the trial with the fault as set in `setup` (call draw_failure first for the Section 6.3 draws).
/// Deterministic: same setup and seed, same result.
FailureTrialResult run_failure_trial(const FailureTrialSetup& setup, std::uint64_t seed);

}  // namespace row::sim
