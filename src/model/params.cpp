#include "row/model/params.hpp"

#include <cmath>
#include <sstream>

namespace row {
namespace {

std::optional<std::string> require(bool ok, const char* name, double value, const char* rule) {
  if (ok) return std::nullopt;
  std::ostringstream os;
  os << "parameter " << name << " = " << value << ": " << rule;
  return os.str();
}

bool positive(double x) { return std::isfinite(x) && x > 0.0; }
bool non_negative(double x) { return std::isfinite(x) && x >= 0.0; }

}  // namespace

std::optional<std::string> validate(const Params& p) {
  const std::optional<std::string> checks[] = {
      require(positive(p.vehicle_length_m), "vehicle_length_m", p.vehicle_length_m, "must be a positive length"),
      require(positive(p.a_max_accel_mps2), "a_max_accel_mps2", p.a_max_accel_mps2, "must be positive"),
      require(positive(p.a_min_brake_mps2), "a_min_brake_mps2", p.a_min_brake_mps2, "must be positive"),
      require(positive(p.a_max_brake_mps2), "a_max_brake_mps2", p.a_max_brake_mps2, "must be positive"),
      require(p.a_min_brake_mps2 <= p.a_max_brake_mps2, "a_min_brake_mps2", p.a_min_brake_mps2,
              "must not exceed a_max_brake_mps2"),
      require(non_negative(p.rho_s), "rho_s", p.rho_s, "must be a non-negative time"),
      require(non_negative(p.rho_human_s), "rho_human_s", p.rho_human_s, "must be a non-negative time"),
      require(positive(p.v_max_mps), "v_max_mps", p.v_max_mps, "must be a positive speed"),
      require(p.feedback_window.count() > 0, "feedback_window_s", to_seconds(p.feedback_window),
              "must be a positive time"),
      require(positive(p.lateral_duration_s), "lateral_duration_s", p.lateral_duration_s, "must be a positive time"),
      require(std::isfinite(p.lane_entry_progress) && p.lane_entry_progress > 0.0 && p.lane_entry_progress < 1.0,
              "lane_entry_progress", p.lane_entry_progress, "must lie strictly between 0 and 1"),
      require(non_negative(p.accel_tolerance_mps2), "accel_tolerance_mps2", p.accel_tolerance_mps2,
              "must be non-negative"),
      require(p.state_freshness.count() > 0, "state_freshness_s", to_seconds(p.state_freshness),
              "must be a positive time"),
      require(positive(p.comfort_brake_mps2) && p.comfort_brake_mps2 <= p.a_max_brake_mps2, "comfort_brake_mps2",
              p.comfort_brake_mps2, "must be positive and at most a_max_brake_mps2"),
      require(positive(p.search_horizon_m), "search_horizon_m", p.search_horizon_m, "must be a positive length"),
      require(non_negative(p.drop_back_speed_delta_mps) && p.drop_back_speed_delta_mps < p.v_max_mps,
              "drop_back_speed_delta_mps", p.drop_back_speed_delta_mps, "must lie in [0, v_max)"),
      require(p.fcfs_retry.count() > 0, "fcfs_retry_s", to_seconds(p.fcfs_retry), "must be a positive time"),
      require(std::isfinite(p.evasive_lateral_speedup) && p.evasive_lateral_speedup >= 1.0, "evasive_lateral_speedup",
              p.evasive_lateral_speedup, "must be at least 1"),
  };
  for (const auto& c : checks) {
    if (c) return c;
  }
  return std::nullopt;
}

}  // namespace row
