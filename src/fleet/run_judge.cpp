#include "row/fleet/run_judge.hpp"

#include <algorithm>

namespace row::fleet {

RunJudge::RunJudge(const scenario::Plan& plan) : plan_(plan), referee_(plan.params) {}

void RunJudge::add_step(Step k, const std::vector<Message>& messages) {
  // A vehicle lost in step k or before: its last state is the newest judged (step k-1 at the latest).
  for (const auto& l : lost_) {
    if (l.step <= k && told_.insert(l.id).second) referee_.vehicle_lost(l.id);
  }
  std::vector<VehicleState> states;
  for (const auto& m : messages) {
    if (const auto* s = std::get_if<VehicleState>(&m)) {
      if (told_.count(s->id) > 0) continue;  // a lost vehicle does not come back (docs/deployment.md)
      states.push_back(*s);
      const auto it = final_.find(s->id);
      if (it == final_.end() || !(s->stamp < it->second.stamp)) final_[s->id] = *s;
    } else {
      referee_.observe(m);
      if (const auto* st = std::get_if<MergeStatus>(&m)) statuses_.push_back(*st);
    }
  }
  referee_.judge(step_time(k + 1, plan_.step), states);
  tally_.add_step(messages);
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
  auto completed = [&](const VehicleId& id) {
    return std::any_of(statuses_.begin(), statuses_.end(),
                       [&](const MergeStatus& s) { return s.vehicle == id && s.phase == MergePhase::completed; });
  };
  auto started = [&](const VehicleId& id) {
    return std::any_of(statuses_.begin(), statuses_.end(),
                       [&](const MergeStatus& s) { return s.vehicle == id && s.phase == MergePhase::started; });
  };
  for (const auto& id : e.completes) {
    if (!completed(id)) out.push_back(id + " was to complete its lane change and did not");
  }
  for (const auto& id : e.stays) {
    const auto it = final_.find(id);
    const bool in_origin = it != final_.end() && it->second.lane == origin_of(id) && it->second.target_lane == it->second.lane;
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
      return s.vehicle == x.vehicle && x.phase == to_string(s.phase) && (x.reason.empty() || x.reason == to_string(s.reason));
    });
    if (!seen) out.push_back("no status " + x.phase + (x.reason.empty() ? "" : " (" + x.reason + ")") + " from " + x.vehicle);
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
