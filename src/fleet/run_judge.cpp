#include "row/fleet/run_judge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace row::fleet {

ForeignIds::ForeignIds(const scenario::Plan& plan) {
  for (const auto& v : plan.vehicles) scenario_.insert(v.setup.id);
}

bool ForeignIds::foreign(const Message& m) {
  const VehicleId& id = sender_of(m);
  if (scenario_.count(id) > 0) return false;
  if (seen_.insert(id).second) heard_.push_back(id);
  return true;
}

RunJudge::RunJudge(const scenario::Plan& plan) : plan_(plan), referee_(plan.params), foreign_(plan) {
  for (const auto& v : plan.vehicles) {
    if (v.setup.role == Role::merging) targets_[v.setup.id] = v.setup.target_lane;
  }
}

bool follows_motion(const VehicleState& last, const VehicleState& next, const Params& p) noexcept {
  const double dt = std::abs(to_seconds(next.stamp - last.stamp));
  const double a = std::max(p.a_max_accel_mps2, p.a_max_brake_mps2);
  const double expected = last.position_m + last.speed_mps * to_seconds(next.stamp - last.stamp);
  return std::abs(next.position_m - expected) <= 0.5 * a * dt * dt + 1.0 &&
         std::abs(next.speed_mps - last.speed_mps) <= a * dt + 0.5;
}

bool RunJudge::add_state(const VehicleState& s) {
  const auto [last, first] = track_.emplace(s.id, s);
  if (!first) {
    // The initial state (stamp 0) is written before a vehicle's first step, whenever it starts: a real-time
    // vehicle that starts late steps on from it at the current step, one step of motion from its first stepped
    // state whatever the stamps between them say.
    VehicleState from = last->second;
    if (from.stamp == Time{} && s.stamp > plan_.step) from.stamp = s.stamp - plan_.step;
    if (!follows_motion(from, s, plan_.params)) {
      contradicted_states_.push_back({s, from.position_m + from.speed_mps * to_seconds(s.stamp - from.stamp)});
      return false;
    }
    if (!(s.stamp < last->second.stamp)) last->second = s;
  }
  const auto it = final_.find(s.id);
  if (it == final_.end() || !(s.stamp < it->second.stamp)) final_[s.id] = s;
  const auto target = targets_.find(s.id);
  if (target == targets_.end() || s.lane != target->second || s.target_lane != s.lane) return true;
  const auto [done, fresh] = completed_.emplace(s.id, s.stamp);
  if (!fresh && s.stamp < done->second) done->second = s.stamp;
  return true;
}

std::optional<std::string> RunJudge::contradiction(const MergeStatus& s) const {
  const auto target = targets_.find(s.vehicle);
  if (target == targets_.end()) return std::string{"not a merging vehicle of the scenario"};
  if (s.phase != MergePhase::completed || completed_.count(s.vehicle) > 0) return std::nullopt;
  const auto it = final_.find(s.vehicle);
  if (it == final_.end()) return std::string{"no state of it"};
  const VehicleState& x = it->second;
  char why[96];
  std::snprintf(why, sizeof why, "its states show lane %d (moving to %d, progress %.2f), target %d", x.lane,
                x.target_lane, x.lateral_progress, target->second);
  return std::string{why};
}

void RunJudge::add_step(Step k, const std::vector<Message>& messages) {
  // A vehicle lost in step k or before: its last state is the newest judged (step k-1 at the latest).
  for (const auto& l : lost_) {
    if (l.step <= k && told_.insert(l.id).second) referee_.vehicle_lost(l.id);
  }
  // The states first: a status is held against the newest state of its vehicle, this step's included.
  std::vector<VehicleState> states;
  std::vector<Message> taken;
  for (const auto& m : messages) {
    if (foreign_.foreign(m)) {  // no vehicle of the scenario: nothing it claims is judged, nor judged against
      if (const auto* st = std::get_if<MergeStatus>(&m)) contradicted_.push_back({*st, "no vehicle of the scenario"});
      continue;
    }
    const auto* s = std::get_if<VehicleState>(&m);
    if (!s) continue;
    if (told_.count(s->id) > 0) continue;  // a lost vehicle does not come back (docs/deployment.md)
    if (add_state(*s)) states.push_back(*s);
  }
  for (const auto& m : messages) {
    if (std::holds_alternative<VehicleState>(m) || foreign_.foreign(m)) continue;
    if (const auto* st = std::get_if<MergeStatus>(&m)) {
      if (auto why = contradiction(*st)) {
        contradicted_.push_back({*st, std::move(*why)});
        continue;
      }
      statuses_.push_back(*st);
    }
    referee_.observe(m);
    taken.push_back(m);
  }
  referee_.judge(step_time(k + 1, plan_.step), states);
  tally_.add_step(taken);
}

std::optional<Time> RunJudge::completed_at(const VehicleId& id) const {
  const auto it = completed_.find(id);
  return it == completed_.end() ? std::nullopt : std::optional<Time>(it->second);
}

void RunJudge::add_lost(LostVehicle lost) {
  for (auto& l : lost_) {
    if (l.id != lost.id) continue;
    l.why = std::move(lost.why);
    return;
  }
  lost_.push_back(std::move(lost));
}

std::size_t RunJudge::lost_area_entries() const noexcept {
  return static_cast<std::size_t>(
      std::count_if(referee_.violations().begin(), referee_.violations().end(),
                    [](const Violation& v) { return v.kind == ViolationKind::entered_lost_area; }));
}

std::vector<std::string> RunJudge::unmet() const {
  const scenario::Expectations& e = plan_.expect;
  std::vector<std::string> out;
  auto origin_of = [&](const VehicleId& id) {
    for (const auto& v : plan_.vehicles) {
      if (v.setup.id == id) return v.setup.lane;
    }
    return LaneIndex{-1};
  };
  auto completed = [&](const VehicleId& id) { return completed_at(id).has_value(); };
  auto started = [&](const VehicleId& id) {
    return std::any_of(statuses_.begin(), statuses_.end(),
                       [&](const MergeStatus& s) { return s.vehicle == id && s.phase == MergePhase::started; });
  };
  for (const auto& id : e.completes) {
    if (!completed(id)) out.push_back(id + " was to complete its lane change and did not");
  }
  for (const auto& id : e.stays) {
    const auto it = final_.find(id);
    const bool in_origin =
        it != final_.end() && it->second.lane == origin_of(id) && it->second.target_lane == it->second.lane;
    if (completed(id) || !in_origin) out.push_back(id + " was to stay in its lane and did not");
  }
  for (const auto& id : e.returns) {
    const auto it = tally_.tallies().find(id);
    if (it == tally_.tallies().end() || it->second.returns == 0) out.push_back(id + " was to go back and did not");
  }
  for (const auto& id : e.never_started) {
    if (started(id)) out.push_back(id + " was never to start a lateral move and did");
  }
  for (const auto& id : e.innocent) {
    for (const auto& v : referee_.violations()) {
      if (v.vehicle == id) out.push_back(id + " was to break no rule and " + to_string(v.kind) + " of " + v.against);
    }
  }
  for (const auto& b : e.blamed) {
    const bool seen = std::any_of(referee_.violations().begin(), referee_.violations().end(), [&](const Violation& v) {
      return v.vehicle == b.vehicle && (b.against.empty() || v.against == b.against) &&
             (b.kind.empty() || b.kind == to_string(v.kind));
    });
    if (!seen) {
      out.push_back("no violation " + (b.kind.empty() ? std::string("of any kind") : b.kind) + " by " + b.vehicle +
                    (b.against.empty() ? std::string() : " against " + b.against));
    }
  }
  for (const auto& x : e.statuses) {
    const bool seen = std::any_of(statuses_.begin(), statuses_.end(), [&](const MergeStatus& s) {
      return s.vehicle == x.vehicle && x.phase == to_string(s.phase) &&
             (x.reason.empty() || x.reason == to_string(s.reason));
    });
    if (!seen)
      out.push_back("no status " + x.phase + (x.reason.empty() ? "" : " (" + x.reason + ")") + " from " + x.vehicle);
  }
  if (e.collisions && referee_.collisions().size() != *e.collisions) {
    out.push_back(std::to_string(*e.collisions) + " collisions expected, " +
                  std::to_string(referee_.collisions().size()) + " seen");
  }
  for (const auto& id : e.lost) {
    const bool seen = std::any_of(lost_.begin(), lost_.end(), [&](const LostVehicle& l) { return l.id == id; });
    if (!seen) out.push_back(id + " was to be lost and was not");
  }
  return out;
}

}  // namespace row::fleet
