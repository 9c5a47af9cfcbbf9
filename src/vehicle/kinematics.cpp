#include "row/vehicle/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace row {

double clamp_acceleration(double a_mps2, const Params& p) noexcept {
  if (std::isnan(a_mps2)) return 0.0;
  return std::clamp(a_mps2, -p.a_max_brake_mps2, p.a_max_accel_mps2);
}

LongitudinalState advance(const LongitudinalState& x, double a_mps2, double dt_s, const Params& p) noexcept {
  const double a = clamp_acceleration(a_mps2, p);
  const double v0 = std::clamp(x(1), 0.0, p.v_max_mps);
  // Time within the step at which the speed would reach a bound (0 or v_max); the rest is spent at that bound.
  double t_moving = dt_s;
  double v_bound = v0;
  if (a < 0.0 && v0 + a * dt_s < 0.0) {
    t_moving = v0 / -a;
    v_bound = 0.0;
  } else if (a > 0.0 && v0 + a * dt_s > p.v_max_mps) {
    t_moving = (p.v_max_mps - v0) / a;
    v_bound = p.v_max_mps;
  }
  Eigen::Matrix2d A;
  A << 1.0, t_moving, 0.0, 1.0;
  const Eigen::Vector2d B(t_moving * t_moving / 2.0, t_moving);
  LongitudinalState out = A * LongitudinalState(x(0), v0) + B * a;
  if (t_moving < dt_s) {
    out(1) = v_bound;
    out(0) += v_bound * (dt_s - t_moving);
  }
  out(1) = std::clamp(out(1), 0.0, p.v_max_mps);
  return out;
}

LateralState advance_lateral(LateralState s, double dt_s, const Params& p, double return_speedup) noexcept {
  if (!s.moving()) return s;
  const double rate = dt_s / p.lateral_duration_s;
  if (s.returning) {
    s.progress -= rate * return_speedup;
    if (s.progress <= 1e-9) {
      s.progress = 0.0;
      s.target_lane = s.lane;
      s.returning = false;
    }
  } else {
    s.progress += rate;
    if (s.progress >= 1.0 - 1e-9) {  // absorbs the rounding of dt / duration sums
      s.progress = 0.0;
      s.lane = s.target_lane;
    }
  }
  return s;
}

bool occupies(const LateralState& s, LaneIndex lane) noexcept {
  return s.lane == lane || (s.moving() && s.target_lane == lane);
}

}  // namespace row
