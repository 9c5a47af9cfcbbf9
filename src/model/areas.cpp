#include "row/model/areas.hpp"

#include <algorithm>
#include <cmath>

namespace row {
namespace {

double positive_part(double x) noexcept { return std::max(0.0, x); }

bool speeds_in_range(double a, double b, const Params& p) noexcept {
  return speed_in_range(a, p) && speed_in_range(b, p);
}

}  // namespace

bool speed_in_range(double v_mps, const Params& p) noexcept {
  return std::isfinite(v_mps) && v_mps >= 0.0 && v_mps <= p.v_max_mps;
}

// Eq 1-2
std::optional<double> braking_deceleration(double v_follower_mps, const Params& p) noexcept {
  if (!speed_in_range(v_follower_mps, p)) return std::nullopt;
  return p.a_min_brake_mps2 + (v_follower_mps / p.v_max_mps) * (p.a_max_brake_mps2 - p.a_min_brake_mps2);
}

// Eq 1-1
std::optional<double> forbidden_area(double v_leader_mps, double v_follower_mps, double rho_s,
                                     const Params& p) noexcept {
  if (!speeds_in_range(v_leader_mps, v_follower_mps, p) || !std::isfinite(rho_s) || rho_s < 0.0) return std::nullopt;
  const double a_f_brake = *braking_deceleration(v_follower_mps, p);
  return positive_part(v_follower_mps * rho_s + v_follower_mps * v_follower_mps / (2.0 * a_f_brake) -
                       v_leader_mps * v_leader_mps / (2.0 * p.a_max_brake_mps2));
}

// Eq 4-1, 4-2
std::optional<double> forbidden_l1(double v_ego_mps, double v_l1_mps, const Params& p) noexcept {
  return forbidden_area(v_l1_mps, v_ego_mps, p.rho_s, p);
}

// Eq 5-1, 5-2
std::optional<double> forbidden_l2(double v_ego_mps, double v_l2_mps, const Params& p) noexcept {
  return forbidden_area(v_l2_mps, v_ego_mps, p.rho_s, p);
}

// Eq 6-1, 6-2
std::optional<double> forbidden_f2(double v_ego_mps, double v_f2_mps, const Params& p) noexcept {
  return forbidden_area(v_ego_mps, v_f2_mps, p.rho_human_s, p);
}

// Eq 7
std::optional<double> negotiable_boundary_f2(double v_ego_mps, double v_f2_mps, const Params& p) noexcept {
  if (!speeds_in_range(v_ego_mps, v_f2_mps, p)) return std::nullopt;
  const double rho_h = p.rho_human_s;
  const double v_after_reaction = v_f2_mps + p.a_max_accel_mps2 * rho_h;
  return positive_part(v_f2_mps * rho_h + p.a_max_accel_mps2 * rho_h * rho_h / 2.0 +
                       v_after_reaction * v_after_reaction / (2.0 * p.a_min_brake_mps2) -
                       v_ego_mps * v_ego_mps / (2.0 * p.a_max_brake_mps2));
}

std::optional<double> negotiable_area_f2(double v_ego_mps, double v_f2_mps, const Params& p) noexcept {
  const auto boundary = negotiable_boundary_f2(v_ego_mps, v_f2_mps, p);
  const auto forbidden = forbidden_f2(v_ego_mps, v_f2_mps, p);
  if (!boundary || !forbidden) return std::nullopt;
  return positive_part(*boundary - *forbidden);
}

std::optional<double> rss_safe_distance(double v_front_mps, double v_rear_mps, double rho_s, const Params& p) noexcept {
  if (!speeds_in_range(v_front_mps, v_rear_mps, p) || !std::isfinite(rho_s) || rho_s < 0.0) return std::nullopt;
  const double v_after_reaction = v_rear_mps + p.a_max_accel_mps2 * rho_s;
  return positive_part(v_rear_mps * rho_s + p.a_max_accel_mps2 * rho_s * rho_s / 2.0 +
                       v_after_reaction * v_after_reaction / (2.0 * p.a_min_brake_mps2) -
                       v_front_mps * v_front_mps / (2.0 * p.a_max_brake_mps2));
}

std::optional<double> rss_front(double v_ego_mps, double v_leader_mps, const Params& p) noexcept {
  return rss_safe_distance(v_leader_mps, v_ego_mps, p.rho_s, p);
}

std::optional<double> rss_rear(double v_ego_mps, double v_f2_mps, const Params& p) noexcept {
  return rss_safe_distance(v_ego_mps, v_f2_mps, p.rho_human_s, p);
}

// Eq 10
std::optional<double> elude_time(double v_ego_mps, double v_f2_mps, double t_merging_s, double f2_accel_mps2,
                                 const Params& p) noexcept {
  if (!std::isfinite(t_merging_s) || t_merging_s < 0.0 || !std::isfinite(f2_accel_mps2) || f2_accel_mps2 <= 0.0) {
    return std::nullopt;
  }
  const auto forbidden = forbidden_f2(v_ego_mps, v_f2_mps, p);
  if (!forbidden) return std::nullopt;
  const double room = (v_ego_mps - v_f2_mps) * t_merging_s + *forbidden;
  if (room <= 0.0) return 0.0;
  return positive_part(std::sqrt(room / f2_accel_mps2) - p.rho_s);
}

}  // namespace row
