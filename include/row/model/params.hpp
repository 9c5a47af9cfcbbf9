#pragma once
/// @file
/// @brief The one parameter set of the right-of-way model and of both lane-change strategies.
///
/// Defaults are the paper's (Section 5.1) where the paper gives a value; the others are this project's choices,
/// each documented here and in docs/experiments.md. Every value carries its unit in its name.

#include <optional>
#include <string>

#include "row/model/time.hpp"

namespace row {

struct Params {
  // --- The paper, Section 5.1 -------------------------------------------------------------------------------------
  double vehicle_length_m = 5.0;  ///< l_vehicle: every vehicle has the same size (A3).
  double a_max_accel_mps2 = 2.0;  ///< a_max,accel: the largest acceleration.
  double a_min_brake_mps2 = 2.0;  ///< a_min,brake: the gentlest braking a follower is guaranteed to apply.
  double a_max_brake_mps2 = 6.0;  ///< a_max,brake: the hardest braking any vehicle can apply.
  double rho_s = 0.1;             ///< rho: reaction time lag of an automated vehicle.
  double rho_human_s = 1.0;       ///< rho_human: reaction time lag of a human driver.
  double v_max_mps = 30.0;        ///< v_max: the lane's speed limit.
  Duration feedback_window = std::chrono::seconds{3};  ///< Section 3.5.2: how long V_ego waits for V_f2's answer.

  // --- This project's choices (docs/experiments.md gives the reasons) -----------------------------------------------
  /// Duration of the full lateral move from one lane centre to the next. During the move the merging vehicle occupies
  /// both lanes (A4).
  double lateral_duration_s = 4.0;
  /// Share of the lateral move after which the merging vehicle has partly entered the target lane (Section 6.2:
  /// "has partially entered L2"). Before it, the vehicle is still within its own lane.
  double lane_entry_progress = 0.25;
  /// A neighbour's acceleration above this counts as accelerating, below its negative as braking (Eq 2-3: a_f2 <= 0,
  /// a_l1 >= 0, a_l2 >= 0). Zero reproduces the paper; a positive value absorbs sensor noise.
  double accel_tolerance_mps2 = 0.0;
  /// A peer's state older than this is stale: silence from it is never taken as acquiescence.
  Duration state_freshness = std::chrono::milliseconds{500};
  /// Comfortable deceleration a vehicle uses when it yields or adjusts (not an emergency brake).
  double comfort_brake_mps2 = 2.0;
  /// How far ahead and behind the merging vehicle looks for a gap in the target lane.
  double search_horizon_m = 200.0;
  /// When no gap within the horizon fits, the merging vehicle drops back this much slower than the target lane so
  /// that new gaps come alongside.
  double drop_back_speed_delta_mps = 3.0;
  /// FCFS (Section 6.1): when three or more vehicles want one area, each gives up for now and shows a new intent
  /// after (1 + its rank) times this.
  Duration fcfs_retry = std::chrono::seconds{2};
  /// Section 6.2.2 ii: a return "with the largest possible lateral acceleration" runs this many times faster than a
  /// normal lateral move (2: the whole move in half the time, a lateral acceleration four times as large).
  double evasive_lateral_speedup = 2.0;
};

/// @brief Checks every value: finite, positive where it must be, a_min_brake <= a_max_brake, ...
/// @return std::nullopt when the set is valid, otherwise a message naming the first bad value and why.
/// Does not allocate unless it returns a message. Thread-safe.
std::optional<std::string> validate(const Params& params);

}  // namespace row
