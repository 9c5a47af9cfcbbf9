#include "merging_base.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "row/model/areas.hpp"

namespace row::detail {
namespace {

// How close to f2's forbidden area the ego may come during its move before it stops slowing down.
constexpr double kRearMargin_m = 5.0;

}  // namespace

double MergingBase::adjust(const StrategyInput& in) const {
  return adjustment_acceleration(*in.ego, setup_.origin_lane, setup_.target_lane, *in.perceived, refused_,
                                 setup_.kind == StrategyKind::rss, setup_.params);
}

void MergingBase::give_up(Time now) {
  if (!finished()) give_up_at_ = now;
}

void MergingBase::send_status(const StrategyInput& in, MergePhase phase, StatusReason why, StrategyOutput& out) {
  MergeStatus s;
  s.vehicle = setup_.self;
  s.request_id = current_request_;
  s.phase = phase;
  s.reason = why;
  s.stamp = in.now;
  stats_.last_reason = why;
  out.send.emplace_back(s);
}

void MergingBase::send_intent(const StrategyInput& in, bool active, StrategyOutput& out) {
  if (active && !intent_since_) intent_since_ = in.now;
  MergeIntent i;
  i.vehicle = setup_.self;
  i.from_lane = setup_.origin_lane;
  i.to_lane = setup_.target_lane;
  i.since = intent_since_.value_or(in.now);
  i.active = active;
  i.stamp = in.now;
  out.send.emplace_back(i);
}

void MergingBase::start_move(const StrategyInput& in, StatusReason why, RequestId request, StrategyOutput& out) {
  current_request_ = request;
  if (!stats_.started_at) stats_.started_at = in.now;
  if (!signals_before_move()) send_intent(in, true, out);
  out.lateral = LateralCommand::start;
  following_f2_ = false;
  stage_ = Stage::action;
  send_status(in, MergePhase::started, why, out);
}

void MergingBase::negotiate(const StrategyInput&, const Neighbours&, StrategyOutput&) {}
void MergingBase::end_negotiation(Time) { stage_ = Stage::longitudinal_adjustment; }

bool MergingBase::arbitrate(const StrategyInput& in, StrategyOutput& out) {
  for (const auto& i : in.intents) {
    auto it = intents_.find(i.vehicle);
    if (it == intents_.end() || it->second.stamp <= i.stamp) intents_[i.vehicle] = i;
  }
  if (retry_at_) {
    if (in.now < *retry_at_) return false;
    retry_at_.reset();
    if (signals_before_move()) {
      send_intent(in, true, out);  // a new intent, shown now; the move may follow from the next step
      return false;
    }
  }
  MergeIntent own;
  own.vehicle = setup_.self;
  own.from_lane = setup_.origin_lane;
  own.to_lane = setup_.target_lane;
  own.since = intent_since_.value_or(in.now);
  const FcfsVerdict v = judge_fcfs(own, *in.ego, intents_, *in.perceived, setup_.params);
  switch (v.outcome) {
    case FcfsOutcome::clear: yielding_to_.reset(); return true;
    case FcfsOutcome::yield:
      if (stage_ == Stage::negotiation) end_negotiation(in.now);
      if (yielding_to_ != v.winner) send_status(in, MergePhase::declined, StatusReason::yielded, out);
      yielding_to_ = v.winner;
      return false;
    case FcfsOutcome::contended:
      if (v.rank == 0) {  // the first of them keeps its claim, so that the contest resolves
        yielding_to_.reset();
        return true;
      }
      if (stage_ == Stage::negotiation) end_negotiation(in.now);
      send_status(in, MergePhase::declined, StatusReason::contended, out);
      if (intent_since_) send_intent(in, false, out);
      intent_since_.reset();
      retry_at_ = in.now + setup_.params.fcfs_retry * static_cast<Duration::rep>(1 + v.rank);
      yielding_to_.reset();
      return false;
  }
  return true;
}

const Perceived* MergingBase::intruder(const StrategyInput& in) const {
  const Params& p = setup_.params;
  const VehicleState& ego = *in.ego;
  const Perceived* found = nullptr;
  for (const auto& [id, x] : *in.perceived) {
    const VehicleState& s = x.state;
    if (id == setup_.self || s.target_lane != setup_.target_lane || s.lane == s.target_lane) continue;
    const bool ahead = s.position_m > ego.position_m;
    const double d = ahead ? gap_ahead(ego, s, p) : gap_behind(ego, s, p);
    const auto f = ahead ? forbidden_l2(ego.speed_mps, s.speed_mps, p) : forbidden_f2(ego.speed_mps, s.speed_mps, p);
    if (d < f.value_or(0.0) &&
        (!found || std::abs(s.position_m - ego.position_m) < std::abs(found->state.position_m - ego.position_m))) {
      found = &x;
    }
  }
  return found;
}

StrategyOutput MergingBase::step(const StrategyInput& given) {
  // Vehicles no longer heard are not gone: judge them where they would be by now.
  const auto reckoned = dead_reckoned(*given.perceived, given.now, setup_.params);
  StrategyInput moved;
  if (reckoned) {
    moved = given;
    moved.perceived = &*reckoned;
  }
  const StrategyInput& in = reckoned ? moved : given;
  StrategyOutput out;
  const Params& p = setup_.params;
  const VehicleState& ego = *in.ego;
  const Neighbours n = find_neighbours(ego, setup_.origin_lane, setup_.target_lane, *in.perceived, p.search_horizon_m);

  if (give_up_at_ && !finished()) {
    stage_ = Stage::aborted;
    send_status(in, MergePhase::aborted, StatusReason::gave_up, out);
    send_intent(in, false, out);
    if (ego.lane != ego.target_lane) out.lateral = LateralCommand::return_;
    return out;
  }
  // The turn signal comes on one step before anything else: a vehicle that decided on the same step as its intent
  // was shown would not have let the others hear it (FCFS needs intents to be heard before the moves they claim).
  bool signalled_now = false;
  if (signals_before_move() && !intent_since_ && !finished() && !retry_at_) {
    send_intent(in, true, out);
    signalled_now = true;
  }

  switch (stage_) {
    case Stage::longitudinal_adjustment:
      out.accel_mps2 = adjust(in);
      if (arbitrate(in, out) && !signalled_now) start_or_negotiate(in, n, out);
      break;
    case Stage::negotiation:
      out.accel_mps2 = adjust(in);
      if (arbitrate(in, out)) negotiate(in, n, out);
      break;
    case Stage::action:
      if (ego.lane == setup_.target_lane) {
        stage_ = Stage::completed;
        stats_.completed_at = in.now;
        send_status(in, MergePhase::completed, StatusReason::lane_reached, out);
        send_intent(in, false, out);
        break;
      }
      act(in, n, out);
      break;
    case Stage::returning:
      out.accel_mps2 = return_acceleration(in, n);
      if (ego.lane == ego.target_lane && ego.lane == setup_.origin_lane) stage_ = Stage::longitudinal_adjustment;
      break;
    case Stage::completed:
    case Stage::aborted: {
      // Keep the lane: follow the leader at its speed.
      const Perceived* leader = find_neighbours(ego, ego.lane, ego.lane, *in.perceived, p.search_horizon_m).l1;
      const double v_goal = leader ? leader->state.speed_mps : ego.speed_mps;
      out.accel_mps2 = std::min(std::clamp(0.8 * (v_goal - ego.speed_mps), -p.comfort_brake_mps2, p.a_max_accel_mps2),
                                follow_limit(ego, leader, p));
      break;
    }
  }
  return out;
}

void MergingBase::act(const StrategyInput& in, const Neighbours& n, StrategyOutput& out) {
  const Params& p = setup_.params;
  const VehicleState& ego = *in.ego;
  // Match the target lane's speed while keeping out of both leaders' forbidden areas (A4: both lanes are ours).
  const double v_goal = n.l2 ? n.l2->state.speed_mps : (n.f2 ? n.f2->state.speed_mps : ego.speed_mps);
  // Section 6.2.2 and type 6: a vehicle moves into the target lane inside our forbidden areas. Not yet in the
  // target lane: stop merging. Partly in it: go back with the largest lateral acceleration.
  // A vehicle of our own origin lane occupies it as well as the target lane (A4): going back does not escape it.
  // Behind us it is f1 following too early (its responsibility); ahead of us (type 6) we stop merging only while we
  // have not entered the target lane, and otherwise brake behind it like behind any leader.
  if (const Perceived* x = intruder(in)) {
    const bool entered = ego.lateral_progress >= p.lane_entry_progress;
    const bool same_origin = x->state.lane == setup_.origin_lane;
    if (!same_origin) {
      begin_return(in, n, StatusReason::intrusion, entered ? p.evasive_lateral_speedup : 1.0, out);
      return;
    }
    if (!entered && x->state.position_m > ego.position_m) {
      begin_return(in, n, StatusReason::space_ahead_lost, 1.0, out);
      return;
    }
  }
  double a = std::clamp(0.8 * (v_goal - ego.speed_mps), -p.comfort_brake_mps2, p.a_max_accel_mps2);

  const bool f2_accelerating =
      n.f2 && n.f2->state.accel_mps2 > p.accel_tolerance_mps2 &&
      gap_behind(ego, n.f2->state, p) < negotiable_boundary_f2(ego.speed_mps, n.f2->state.speed_mps, p).value_or(0.0);
  if (f2_accelerating || following_f2_) {
    const double v_after = std::min(p.v_max_mps, std::max(ego.speed_mps, n.f2 ? n.f2->state.speed_mps : 0.0));
    const bool entered = ego.lateral_progress >= p.lane_entry_progress;
    if (!entered) {
      begin_return(in, n, StatusReason::f2_accelerated, 1.0, out);  // 6.2.1 i: stop merging
      return;
    }
    if (space_ahead_sufficient(ego, n, v_after)) {
      following_f2_ = true;  // 6.2.1 ii: accelerate like f2 and complete
      if (n.f2) a = std::max(a, std::min(n.f2->state.accel_mps2, p.a_max_accel_mps2));
    } else {
      begin_return(in, n, StatusReason::f2_accelerated, 1.0, out);  // 6.2.1 iii
      return;
    }
  }
  // Never brake into f2's forbidden area: slowing down in front of f2 lengthens F(f2,ego) (Eq 6) while the gap
  // stays. Close to its boundary, keep at least f2's speed.
  if (n.f2) {
    const double d = gap_behind(ego, n.f2->state, p);
    const double f = forbidden_f2(ego.speed_mps, n.f2->state.speed_mps, p).value_or(0.0);
    if (d < f + kRearMargin_m) a = std::max({a, 0.0, 0.8 * (n.f2->state.speed_mps - ego.speed_mps)});
  }
  a = std::min({a, follow_limit(ego, n.l1, p), follow_limit(ego, n.l2, p)});
  out.accel_mps2 = a;
}

double MergingBase::return_acceleration(const StrategyInput& in, const Neighbours& n) const {
  const Params& p = setup_.params;
  const VehicleState& ego = *in.ego;
  // On the way back the ego still occupies the target lane until it has left it: keep out of l2's forbidden area as
  // well as l1's (the adjustment's pace towards a gap must not carry it into l2), and do not slow down for the
  // search in front of f2, whose acceleration is what sends it back: the adjustment's deceleration (towards the lane
  // speed less drop_back_speed_delta_mps) waits until the ego is back in its own lane.
  if (!occupies_lane(ego, setup_.target_lane)) return std::min(adjust(in), follow_limit(ego, n.l1, p));
  return std::min({std::max(adjust(in), 0.0), follow_limit(ego, n.l1, p), follow_limit(ego, n.l2, p)});
}

void MergingBase::begin_return(const StrategyInput& in, const Neighbours& n, StatusReason why, double speedup,
                               StrategyOutput& out) {
  const Params& p = setup_.params;
  const VehicleState& ego = *in.ego;
  if (n.f2 && stats_.started_at && n.f2->state.accel_mps2 > 0.0) {
    // Eq 10: the time left to get back, against the time the way back takes.
    const double t_merging = to_seconds(in.now - *stats_.started_at);
    stats_.elude_time_s =
        elude_time(ego.speed_mps, n.f2->state.speed_mps, t_merging, n.f2->state.accel_mps2, p).value_or(0.0);
    stats_.return_time_needed_s = ego.lateral_progress * p.lateral_duration_s / speedup;
  }
  ++stats_.returns;
  // f2 broke the agreement: its area stays forbidden to us.
  if (why == StatusReason::f2_accelerated && n.f2) refused_.insert(n.f2->state.id);
  following_f2_ = false;
  stage_ = Stage::returning;
  out.lateral = LateralCommand::return_;
  out.lateral_speedup = speedup;
  out.accel_mps2 = return_acceleration(in, n);
  send_status(in, MergePhase::returned, why, out);
}

}  // namespace row::detail
