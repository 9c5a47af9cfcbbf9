#pragma once
/// @file
/// @brief Vehicle kinematics: longitudinal motion within the limits of Params, and the lateral move of A4.
///
/// Longitudinal state x = (s, v) in an Eigen vector, advanced exactly for a constant acceleration over a step:
/// x' = A x + B a with A = [1 dt; 0 1], B = [dt^2/2; dt], except that speed never leaves [0, v_max]: when it would,
/// the vehicle reaches the bound within the step and holds it for the rest. The lateral move takes
/// lateral_duration_s; while it lasts the vehicle occupies both lanes (A4).

#include <Eigen/Core>

#include "row/model/params.hpp"
#include "row/protocol/messages.hpp"

namespace row {

/// Position and speed along the road.
using LongitudinalState = Eigen::Vector2d;

/// @return a clamped to [-a_max_brake, a_max_accel] (NaN becomes 0).
double clamp_acceleration(double a_mps2, const Params& p) noexcept;

/// @brief Advances (s, v) by dt with the constant acceleration a (first clamped to the limits).
/// @return the new state; speed stays within [0, v_max] and position never decreases.
LongitudinalState advance(const LongitudinalState& x, double a_mps2, double dt_s, const Params& p) noexcept;

/// What the strategy asks of the lateral motion in one step.
enum class LateralCommand : std::uint8_t {
  keep = 0,     ///< stay in the lane (or continue a move in progress)
  start = 1,    ///< start moving towards the target lane
  return_ = 2,  ///< move back to the origin lane
};

/// Lateral position: lane, target lane and progress 0..1 between their centres.
struct LateralState {
  LaneIndex lane = 0;
  LaneIndex target_lane = 0;
  double progress = 0.0;
  bool returning = false;
  bool moving() const noexcept { return lane != target_lane; }
};

/// @brief Advances the lateral move by dt. Reaching progress 1 puts the vehicle in the target lane; returning to 0
/// ends the move in the origin lane. A return moves at `return_speedup` times the normal lateral speed (Section 6.2.2:
/// "with the largest possible lateral acceleration").
LateralState advance_lateral(LateralState s, double dt_s, const Params& p, double return_speedup = 1.0) noexcept;

/// @return true while the vehicle occupies `lane`: its own lane, or either lane during a move (A4).
bool occupies(const LateralState& s, LaneIndex lane) noexcept;

}  // namespace row
