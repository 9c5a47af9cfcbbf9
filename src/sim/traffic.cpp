#include "row/sim/traffic.hpp"

#include <algorithm>
#include <string>

#include "row/model/areas.hpp"

namespace row::sim {

std::vector<VehicleSetup> generate_traffic(const TrafficSpec& spec, const Params& p, Rng& rng) {
  std::vector<VehicleSetup> out;
  const double mu = lognormal_location_for_flow(spec.flow_veh_h, spec.sigma);  // Eq 9
  // No vehicle starts inside the forbidden area of the one ahead (Eq 1-1, automated follower at the lane speed).
  const double min_spacing =
      p.vehicle_length_m + forbidden_area(spec.speed_mps, spec.speed_mps, p.rho_s, p).value_or(0.0) + 0.01;
  double x = spec.to_m - rng.uniform() * (3600.0 / spec.flow_veh_h) * spec.speed_mps;
  int index = 0;
  while (x >= spec.from_m) {
    VehicleSetup v;
    v.id = std::string(spec.id_prefix) + std::to_string(index++);
    v.lane = spec.lane;
    v.position_m = x;
    v.speed_mps = spec.speed_mps;
    v.desired_speed_mps = spec.speed_mps;
    v.role = Role::driving;
    v.responder = spec.responder;
    v.consent_probability = spec.consent_probability;
    out.push_back(v);
    const double headway_s = rng.lognormal(mu, spec.sigma);  // Eq 8
    x -= std::max(headway_s * spec.speed_mps, min_spacing);
  }
  return out;
}

}  // namespace row::sim
