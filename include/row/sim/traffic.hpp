#pragma once
/// @file
/// @brief Target-lane traffic with log-normal headways (Eq 8, Eq 9), drawn from a seeded Rng.

#include <vector>

#include "row/model/random.hpp"
#include "row/vehicle/vehicle.hpp"

namespace row::sim {

struct TrafficSpec {
  LaneIndex lane = 2;
  double flow_veh_h = 1200.0;  ///< lambda
  double sigma = 0.8;          ///< log-normal scale (Section 5.1)
  double speed_mps = 20.0;     ///< v_L2
  double from_m = -1000.0;     ///< rearmost position to fill
  double to_m = 300.0;         ///< foremost position to fill
  ResponderKind responder = ResponderKind::probabilistic;
  double consent_probability = 1.0;
  const char* id_prefix = "t";
};

/// @brief Places vehicles from `to_m` backwards to `from_m`, front bumpers one headway h * speed apart, h drawn from
/// the log-normal of Eq 8 with mu from Eq 9. The first vehicle stands a uniform share of a headway behind `to_m`.
/// A headway that would put a vehicle inside the forbidden area of the one ahead (Eq 1-1 with rho, at the lane
/// speed) is lengthened to its boundary.
/// @return the setups, front to back, ids prefix0, prefix1, ...
std::vector<VehicleSetup> generate_traffic(const TrafficSpec& spec, const Params& p, Rng& rng);

}  // namespace row::sim
