#pragma once
/// @file
/// @brief One discretionary lane change in the in-process world (Section 5): V_ego in L1 merges into log-normal
/// traffic in L2. The unit of the closed-loop tests, `row simulate` and the experiments.

#include <cstdint>
#include <vector>

#include "row/sim/world.hpp"
#include "row/vehicle/strategy.hpp"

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
  /// Transport faults on every receiver's channel (World::set_channel_faults); none by default. Each vehicle's
  /// channel is seeded merge_channel_seed(its seed), so a faulty trial is as reproducible as a clean one.
  ChannelFaults channel_faults;
};

struct MergeTrialResult {
  bool completed = false;
  double time_cost_s = 0.0;  ///< from the start to the target lane reached, or the cap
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

/// One vehicle of a trial's world and the seed of its own random stream: the world adds it as
/// `World::add(setup, Rng(seed))`, a vehicle process of a scenario as `Vehicle(setup, params, Rng(seed))`.
struct SeededVehicle {
  VehicleSetup setup;
  std::uint64_t seed = 0;
};

/// @return the vehicles of the trial seeded `seed`, in the order make_merge_world adds them: the ego, then the
/// target lane front to back (for writing a trial as a scenario: `row experiment trial-scenario`).
std::vector<SeededVehicle> merge_trial_vehicles(const MergeTrialSetup& setup, std::uint64_t seed);

/// @return the world run_merge_trial would run, before its first step (for tests and traces).
World make_merge_world(const MergeTrialSetup& setup, std::uint64_t seed);

/// @return a world of `vehicles` (as merge_trial_vehicles lists them, possibly edited: the failure trial gives the
/// traffic a fault) with the setup's params, step and channel faults. make_merge_world is
/// make_merge_world(setup, merge_trial_vehicles(setup, seed)).
World make_merge_world(const MergeTrialSetup& setup, const std::vector<SeededVehicle>& vehicles);

/// @return the seed of the faulty channel of the vehicle seeded `vehicle_seed`: the same value as
/// scenario::channel_seed (which row::sim cannot link), so a fleet run of the trial draws the same losses.
std::uint64_t merge_channel_seed(std::uint64_t vehicle_seed) noexcept;

}  // namespace row::sim
