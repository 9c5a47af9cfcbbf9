// Building blocks of both strategies: the longitudinal adjustment (Section 3.5.1) and the leader guard.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "row/model/areas.hpp"
#include "row/vehicle/strategy.hpp"

namespace row {
namespace {

constexpr double unbounded = std::numeric_limits<double>::infinity();
// Gains of the gap-following controller: desired relative speed = position_gain * position error (capped), then
// acceleration = speed_gain * speed error. Critically damped enough to settle in a gap without overshooting into it.
constexpr double position_gain = 0.25;  // 1/s
constexpr double speed_gain = 0.8;      // 1/s
// A gap is usable when the ego's front can stand anywhere in a window at least this long.
constexpr double window_margin_m = 3.0;  // m

double clamp_speed(double v, const Params& p) { return std::clamp(v, 0.0, p.v_max_mps); }

// The window [lo, hi] of ego front-bumper positions in which the ego clears the follower's required area and the
// leader's forbidden area, at the gap's speed.
struct Window {
  double lo = -unbounded;
  double hi = unbounded;
  double speed = 0.0;
};

double rear_requirement(double v_ego, double v_f, bool refused, bool rss, const Params& p) {
  if (rss) return rss_rear(v_ego, v_f, p).value_or(unbounded);
  return (refused ? negotiable_boundary_f2(v_ego, v_f, p) : forbidden_f2(v_ego, v_f, p)).value_or(unbounded);
}

double front_requirement(double v_ego, double v_l, bool rss, const Params& p) {
  return (rss ? rss_front(v_ego, v_l, p) : forbidden_l2(v_ego, v_l, p)).value_or(unbounded);
}

}  // namespace

GapScene at_lane_speed(const GapScene& scene) noexcept {
  GapScene s = scene;
  if (s.l2) {
    s.v_ego_mps = s.l2->speed_mps;
  } else if (s.f2) {
    s.v_ego_mps = s.f2->speed_mps;
  }
  return s;
}

double follow_limit(const VehicleState& ego, const Perceived* leader, const Params& p) noexcept {
  if (leader == nullptr) return unbounded;
  const double gap = gap_ahead(ego, leader->state, p);
  const double needed = forbidden_area(leader->state.speed_mps, ego.speed_mps, p.rho_s, p).value_or(0.0);
  if (gap >= needed + 2.0 * ego.speed_mps * 0.1 + 1.0) return unbounded;  // comfortably outside: no limit
  if (gap < needed) return -p.a_max_brake_mps2;                           // inside the forbidden area: brake hard
  // Close to the boundary: do not close in faster than the leader.
  return std::min(p.a_max_accel_mps2, speed_gain * (leader->state.speed_mps - ego.speed_mps)) - 0.5;
}

double adjustment_acceleration(const VehicleState& ego, LaneIndex origin, LaneIndex target, const Perception& perceived,
                               const std::set<VehicleId>& refused, bool rss, const Params& p) {
  // Target-lane vehicles within the horizon, front to back.
  std::vector<const Perceived*> lane;
  for (const auto& [id, other] : perceived) {
    if (id == ego.id || !occupies_lane(other.state, target)) continue;
    if (std::abs(other.state.position_m - ego.position_m) > p.search_horizon_m) continue;
    lane.push_back(&other);
  }
  std::sort(lane.begin(), lane.end(),
            [](const Perceived* a, const Perceived* b) { return a->state.position_m > b->state.position_m; });

  const Neighbours own = find_neighbours(ego, origin, origin, perceived, p.search_horizon_m);
  const double l1_limit_position = own.l1 ? own.l1->state.position_m - p.vehicle_length_m -
                                                forbidden_l1(ego.speed_mps, own.l1->state.speed_mps, p).value_or(0.0)
                                          : unbounded;

  double lane_speed = ego.speed_mps;
  if (!lane.empty()) {
    double sum = 0.0;
    for (const auto* v : lane) sum += v->state.speed_mps;
    lane_speed = sum / static_cast<double>(lane.size());
  }

  // Candidate gaps: ahead of the first, between each pair, behind the last.
  std::optional<double> best_target;
  double best_speed = lane_speed;
  for (std::size_t i = 0; i <= lane.size(); ++i) {
    const Perceived* leader = i > 0 ? lane[i - 1] : nullptr;
    const Perceived* follower = i < lane.size() ? lane[i] : nullptr;
    Window w;
    w.speed = leader ? leader->state.speed_mps : (follower ? follower->state.speed_mps : lane_speed);
    const double v_merge = clamp_speed(w.speed, p);
    // Beyond the horizon nothing is known: plan as if a vehicle stood just there, so that a gap is never chosen for
    // room the ego cannot see (and the choice does not flip as vehicles cross the horizon).
    const double leader_x = leader ? leader->state.position_m : ego.position_m + p.search_horizon_m;
    const double leader_v = leader ? leader->state.speed_mps : w.speed;
    w.hi = leader_x - p.vehicle_length_m - front_requirement(v_merge, leader_v, rss, p);
    const double follower_x = follower ? follower->state.position_m : ego.position_m - p.search_horizon_m;
    const double follower_v = follower ? follower->state.speed_mps : w.speed;
    const bool was_refused = follower && refused.count(follower->state.id) > 0;
    w.lo = follower_x + p.vehicle_length_m + rear_requirement(v_merge, follower_v, was_refused, rss, p);
    w.hi = std::min(w.hi, l1_limit_position);
    if (!(w.hi - w.lo >= 2.0 * window_margin_m)) continue;
    const double target_position = std::clamp(ego.position_m, w.lo + window_margin_m, w.hi - window_margin_m);
    if (!best_target || std::abs(target_position - ego.position_m) < std::abs(*best_target - ego.position_m)) {
      best_target = target_position;
      best_speed = w.speed;
    }
  }

  double desired_speed;
  if (best_target) {
    const double relative = std::clamp(position_gain * (*best_target - ego.position_m), -p.drop_back_speed_delta_mps,
                                       p.drop_back_speed_delta_mps);
    desired_speed = clamp_speed(best_speed + relative, p);
  } else {
    desired_speed = clamp_speed(lane_speed - p.drop_back_speed_delta_mps, p);
  }
  double a = std::clamp(speed_gain * (desired_speed - ego.speed_mps), -p.comfort_brake_mps2, p.a_max_accel_mps2);
  return std::min(a, follow_limit(ego, own.l1, p));
}

}  // namespace row
