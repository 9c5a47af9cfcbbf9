#include "row/core/perception.hpp"

#include <cmath>

namespace row {

bool occupies_lane(const VehicleState& v, LaneIndex lane) noexcept {
  return v.lane == lane || (v.target_lane != v.lane && v.target_lane == lane);
}

Neighbours find_neighbours(const VehicleState& ego, LaneIndex origin, LaneIndex target, const Perception& perceived,
                           double horizon_m) {
  Neighbours n;
  auto closer = [&](const Perceived* current, const Perceived& candidate) {
    return current == nullptr ||
           std::abs(candidate.state.position_m - ego.position_m) < std::abs(current->state.position_m - ego.position_m);
  };
  for (const auto& [id, other] : perceived) {
    const double dx = other.state.position_m - ego.position_m;
    if (std::abs(dx) > horizon_m || id == ego.id) continue;
    const bool ahead = dx > 0.0;
    if (occupies_lane(other.state, origin)) {
      auto& slot = ahead ? n.l1 : n.f1;
      if (closer(slot, other)) slot = &other;
    }
    if (target != origin && occupies_lane(other.state, target)) {
      auto& slot = ahead ? n.l2 : n.f2;
      if (closer(slot, other)) slot = &other;
    }
  }
  return n;
}

double gap_ahead(const VehicleState& ego, const VehicleState& leader, const Params& p) noexcept {
  return leader.position_m - p.vehicle_length_m - ego.position_m;
}

double gap_behind(const VehicleState& ego, const VehicleState& follower, const Params& p) noexcept {
  return ego.position_m - p.vehicle_length_m - follower.position_m;
}

GapScene gap_scene(const VehicleState& ego, const Neighbours& n, const Params& p) {
  GapScene s;
  s.v_ego_mps = ego.speed_mps;
  if (n.l1) s.l1 = GapNeighbour{gap_ahead(ego, n.l1->state, p), n.l1->state.speed_mps, n.l1->state.accel_mps2};
  if (n.l2) s.l2 = GapNeighbour{gap_ahead(ego, n.l2->state, p), n.l2->state.speed_mps, n.l2->state.accel_mps2};
  if (n.f2) s.f2 = GapNeighbour{gap_behind(ego, n.f2->state, p), n.f2->state.speed_mps, n.f2->state.accel_mps2};
  return s;
}

bool stream_fresh(const Perceived& v, Time now, const Params& p) noexcept {
  return !v.lost && now - v.state.stamp <= p.state_freshness;
}

std::optional<Perception> dead_reckoned(const Perception& perceived, Time now, const Params& p) {
  std::optional<Perception> out;
  for (const auto& [id, v] : perceived) {
    if (stream_fresh(v, now, p) || now <= v.state.stamp) continue;
    if (!out) out = perceived;
    VehicleState& s = (*out)[id].state;
    s.position_m += s.speed_mps * to_seconds(now - s.stamp);
    s.accel_mps2 = 0.0;
  }
  return out;
}

}  // namespace row
