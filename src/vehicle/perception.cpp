#include "row/vehicle/perception.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace row {

bool occupies_lane(const VehicleState& v, LaneIndex lane) noexcept {
  return v.lane == lane || (v.target_lane != v.lane && v.target_lane == lane);
}

namespace {

bool slot_less(const Perception::LaneSlot& a, const Perception::LaneSlot& b) noexcept {
  if (a.lane != b.lane) return a.lane < b.lane;
  if (a.position_m != b.position_m) return a.position_m < b.position_m;
  return a.item < b.item;
}

// The reference definition, by a walk over every vehicle in id order: the nearest in each lane and direction (the
// first in id order of equally near ones). The lane index below gives the same answer; this one stands when a
// position is not finite.
Neighbours walk_neighbours(const VehicleState& ego, LaneIndex origin, LaneIndex target, const Perception& perceived,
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

// The leader and the follower of `ego` in `lane`, from the lane index: walk_neighbours' answer. Ahead (position >
// ego's, so dx > 0) the distance |dx| grows with the position, behind (dx <= 0) it shrinks: the nearest is next to
// the ego's place in the lane's slots, and equally near ones (equal dx, possibly from distinct positions by rounding)
// sit next to each other; of those the first in id order is the lowest item.
void lane_neighbours(const VehicleState& ego, LaneIndex lane, const Perception& perceived,
                     const std::vector<Perception::LaneSlot>& index, double horizon_m, const Perceived*& leader,
                     const Perceived*& follower) {
  const auto first = std::lower_bound(index.begin(), index.end(), lane,
                                      [](const Perception::LaneSlot& s, LaneIndex l) { return s.lane < l; });
  const auto last =
      std::upper_bound(first, index.end(), lane, [](LaneIndex l, const Perception::LaneSlot& s) { return l < s.lane; });
  const double x = ego.position_m;
  const auto ahead =
      std::upper_bound(first, last, x, [](double v, const Perception::LaneSlot& s) { return v < s.position_m; });
  const auto items = perceived.begin();
  auto pick = [&](const Perception::LaneSlot& s, const Perceived*& best, double& best_d, std::uint32_t& best_item,
                  double d) {
    const auto& item = items[static_cast<std::ptrdiff_t>(s.item)];
    if (item.first == ego.id) return;
    if (best == nullptr || s.item < best_item) {
      best = &item.second;
      best_d = d;
      best_item = s.item;
    }
  };
  double best_d = 0.0;
  std::uint32_t best_item = 0;
  for (auto it = ahead; it != last; ++it) {
    const double d = std::abs(it->position_m - x);
    if (leader != nullptr && d != best_d) break;
    pick(*it, leader, best_d, best_item, d);
  }
  if (leader != nullptr && best_d > horizon_m) leader = nullptr;
  for (auto it = ahead; it != first;) {
    --it;
    const double d = std::abs(it->position_m - x);
    if (follower != nullptr && d != best_d) break;
    pick(*it, follower, best_d, best_item, d);
  }
  if (follower != nullptr && best_d > horizon_m) follower = nullptr;
}

}  // namespace

const std::vector<Perception::LaneSlot>* Perception::lane_index() const {
  if (index_fresh_) return index_usable_ ? &index_ : nullptr;
  const std::size_t n = size();
  const auto items = Base::begin();
  index_usable_ = true;
  std::size_t moving = 0;
  for (auto it = items; it != Base::end(); ++it) {
    const VehicleState& v = it->second.state;
    if (!std::isfinite(v.position_m)) index_usable_ = false;
    if (v.target_lane != v.lane) ++moving;
  }
  // The same slots as before (each vehicle once, the movers twice, none stopped moving): refresh them in their
  // previous order and re-sort it, which positions rarely change (insertion sort: O(n) when nothing overtook).
  bool same_slots = index_.size() == n + moving;
  if (same_slots) {
    for (auto& s : index_) {
      const VehicleState& v = items[static_cast<std::ptrdiff_t>(s.item)].second.state;
      if (s.second && v.target_lane == v.lane) {
        same_slots = false;
        break;
      }
      s.lane = s.second ? v.target_lane : v.lane;
      s.position_m = v.position_m;
    }
  }
  if (!same_slots) {
    index_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const VehicleState& v = items[static_cast<std::ptrdiff_t>(i)].second.state;
      index_.push_back(LaneSlot{v.lane, v.position_m, static_cast<std::uint32_t>(i), false});
      if (v.target_lane != v.lane)
        index_.push_back(LaneSlot{v.target_lane, v.position_m, static_cast<std::uint32_t>(i), true});
    }
  }
  if (index_usable_ && !same_slots) {
    std::sort(index_.begin(), index_.end(), slot_less);
  } else if (index_usable_) {
    for (std::size_t i = 1; i < index_.size(); ++i) {
      const LaneSlot s = index_[i];
      std::size_t j = i;
      for (; j > 0 && slot_less(s, index_[j - 1]); --j) index_[j] = index_[j - 1];
      index_[j] = s;
    }
  }
  index_fresh_ = true;
  return index_usable_ ? &index_ : nullptr;
}

Neighbours find_neighbours(const VehicleState& ego, LaneIndex origin, LaneIndex target, const Perception& perceived,
                           double horizon_m) {
  const auto* index = perceived.lane_index();
  if (index == nullptr || !std::isfinite(ego.position_m)) {
    return walk_neighbours(ego, origin, target, perceived, horizon_m);
  }
  Neighbours n;
  lane_neighbours(ego, origin, perceived, *index, horizon_m, n.l1, n.f1);
  if (target != origin) lane_neighbours(ego, target, perceived, *index, horizon_m, n.l2, n.f2);
  return n;
}

Neighbours find_neighbours_by_walk(const VehicleState& ego, LaneIndex origin, LaneIndex target,
                                   const Perception& perceived, double horizon_m) {
  return walk_neighbours(ego, origin, target, perceived, horizon_m);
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
    if (now <= v.state.stamp) continue;
    if (!out) out = perceived;
    VehicleState& s = (*out)[id].state;
    const double age_s = to_seconds(now - s.stamp);
    if (!stream_fresh(v, now, p)) {
      s.position_m += s.speed_mps * age_s;  // not heard for long: its last speed, no acceleration
      s.accel_mps2 = 0.0;
      continue;
    }
    // Heard lately (a sample or two lost, or real time's one-step delay): its last speed and acceleration, until
    // it would stop.
    const double a = s.accel_mps2;
    const double t = a < 0.0 ? std::min(age_s, s.speed_mps / -a) : age_s;
    s.position_m += s.speed_mps * t + 0.5 * a * t * t;
    s.speed_mps = std::clamp(s.speed_mps + a * t, 0.0, p.v_max_mps);
  }
  return out;
}

}  // namespace row
