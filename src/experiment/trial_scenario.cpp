#include "row/experiment/trial_scenario.hpp"

#include <cstdio>
#include <sstream>

namespace row::experiment {
namespace {

std::string exact(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

const char* responder_name(ResponderKind k) {
  switch (k) {
    case ResponderKind::probabilistic: return "PROBABILISTIC";
    case ResponderKind::human: return "HUMAN";
    case ResponderKind::rational: break;
  }
  return "RATIONAL";
}

}  // namespace

std::string trial_scenario_text(const sim::MergeTrialSetup& s, std::uint64_t seed, const std::string& name) {
  const Params& p = s.params;
  std::ostringstream os;
  os << "# One trial of `row experiment`: run_merge_trial(" << to_string(s.strategy) << ", flow " << exact(s.flow_veh_h)
     << " veh/h, consent " << exact(s.consent_probability) << ", seed " << seed
     << "), every vehicle placed with its own random stream.\n"
     << "schema_version: 1\n"
     << "name: \"" << name << "\"\n"
     << "seed: " << seed << "\n"
     << "vendor: \"cyclonedds\"\n"
     << "clock: LOCKSTEP\n"
     << "step_s: " << exact(to_seconds(s.step)) << "\n"
     << "until_s: " << exact(to_seconds(s.time_cap)) << "\n"
     << "params {\n"
     << "  vehicle_length_m: " << exact(p.vehicle_length_m) << "\n"
     << "  a_max_accel_mps2: " << exact(p.a_max_accel_mps2) << "\n"
     << "  a_min_brake_mps2: " << exact(p.a_min_brake_mps2) << "\n"
     << "  a_max_brake_mps2: " << exact(p.a_max_brake_mps2) << "\n"
     << "  rho_s: " << exact(p.rho_s) << "\n"
     << "  rho_human_s: " << exact(p.rho_human_s) << "\n"
     << "  v_max_mps: " << exact(p.v_max_mps) << "\n"
     << "  feedback_window_s: " << exact(to_seconds(p.feedback_window)) << "\n"
     << "  lateral_duration_s: " << exact(p.lateral_duration_s) << "\n"
     << "  lane_entry_progress: " << exact(p.lane_entry_progress) << "\n"
     << "  accel_tolerance_mps2: " << exact(p.accel_tolerance_mps2) << "\n"
     << "  state_freshness_s: " << exact(to_seconds(p.state_freshness)) << "\n"
     << "  comfort_brake_mps2: " << exact(p.comfort_brake_mps2) << "\n"
     << "  search_horizon_m: " << exact(p.search_horizon_m) << "\n"
     << "  drop_back_speed_delta_mps: " << exact(p.drop_back_speed_delta_mps) << "\n"
     << "}\n";
  for (const auto& v : sim::merge_trial_vehicles(s, seed)) {
    const VehicleSetup& u = v.setup;
    os << "vehicles { id: \"" << u.id << "\" lane: " << u.lane << " position_m: " << exact(u.position_m)
       << " speed_mps: " << exact(u.speed_mps) << " desired_speed_mps: " << exact(u.desired_speed_mps) << " ";
    if (u.role == Role::merging) {
      os << "merging { strategy: " << (u.strategy == StrategyKind::rss ? "RSS" : "NEW")
         << " target_lane: " << u.target_lane << " }";
    } else {
      os << "driving { responder: " << responder_name(u.responder)
         << " consent_probability: " << exact(u.consent_probability) << " }";
    }
    os << " seed: " << v.seed << " }\n";
  }
  return os.str();
}

}  // namespace row::experiment
