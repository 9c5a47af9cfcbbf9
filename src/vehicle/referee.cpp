#include "row/vehicle/referee.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "row/model/areas.hpp"
#include "row/vehicle/perception.hpp"

namespace row {
namespace {

std::string metres(const char* what, double d, double limit) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s: d = %.2f m < %.2f m", what, d, limit);
  return buf;
}

}  // namespace

namespace {

// find_collisions with the caller's scratch vectors (cleared here), so that a referee allocates nothing a step.
std::vector<Collision> collisions_in(const std::vector<VehicleState>& states, Time now, const Params& p,
                                     std::vector<std::size_t>& by_position,
                                     std::vector<std::pair<std::size_t, std::size_t>>& close) {
  // Only vehicles less than a length apart can collide: sweep the states in position order, so a step costs
  // O(n log n), not O(n^2). The pairs come out in the order of the plain double loop over `states` (i < j).
  by_position.resize(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) by_position[i] = i;
  std::sort(by_position.begin(), by_position.end(),
            [&](std::size_t a, std::size_t b) { return states[a].position_m < states[b].position_m; });
  close.clear();
  for (std::size_t k = 0; k < by_position.size(); ++k) {
    const VehicleState& a = states[by_position[k]];
    for (std::size_t m = k + 1; m < by_position.size(); ++m) {
      const VehicleState& b = states[by_position[m]];
      if (b.position_m - a.position_m >= p.vehicle_length_m) break;
      close.emplace_back(std::min(by_position[k], by_position[m]), std::max(by_position[k], by_position[m]));
    }
  }
  std::sort(close.begin(), close.end());
  std::vector<Collision> out;
  for (const auto& [i, j] : close) {
    const VehicleState& a = states[i];
    const VehicleState& b = states[j];
    if (a.id == b.id) continue;  // one vehicle twice (an old and a new sample), not two vehicles
    const bool share_lane = occupies_lane(a, b.lane) || occupies_lane(a, b.target_lane) || occupies_lane(b, a.lane);
    if (!share_lane) continue;
    const bool a_behind = a.position_m < b.position_m || (a.position_m == b.position_m && a.id < b.id);
    out.push_back(a_behind ? Collision{a.id, b.id, now} : Collision{b.id, a.id, now});
  }
  return out;
}

}  // namespace

std::vector<Collision> find_collisions(const std::vector<VehicleState>& states, Time now, const Params& p) {
  std::vector<std::size_t> by_position;
  std::vector<std::pair<std::size_t, std::size_t>> close;
  return collisions_in(states, now, p, by_position, close);
}

const char* to_string(ViolationKind k) noexcept {
  switch (k) {
    case ViolationKind::entered_forbidden_area: return "entered_forbidden_area";
    case ViolationKind::entered_negotiable_area: return "entered_negotiable_area";
    case ViolationKind::entered_granted_area: return "entered_granted_area";
    case ViolationKind::closed_into_forbidden_area: return "closed_into_forbidden_area";
    case ViolationKind::ignored_priority: return "ignored_priority";
    case ViolationKind::entered_lost_area: return "entered_lost_area";
  }
  return "unknown";
}

void Referee::observe(const Message& m) {
  if (const auto* i = std::get_if<MergeIntent>(&m)) {
    intents_[i->vehicle] = *i;
  } else if (const auto* r = std::get_if<MergeRequest>(&m)) {
    requests_[{r->from, r->request_id}] = r->to;
  } else if (const auto* a = std::get_if<MergeResponse>(&m)) {
    // Only an answer from the addressee counts.
    const auto it = requests_.find({a->to, a->request_id});
    if (it != requests_.end() && it->second == a->from) {
      if (a->decision == Decision::consent) granted_[a->from] = a->to;
      if (a->decision == Decision::reject) rejected_.insert({a->to, a->request_id});
    }
  } else if (const auto* s = std::get_if<MergeStatus>(&m)) {
    if (s->phase == MergePhase::started) {
      started_[s->vehicle] = *s;
      // Consent read from f2's motion (no message) and acquiescence both grant the area, unless f2 said no.
      if (s->reason == StatusReason::acquiesced || s->reason == StatusReason::consented) {
        const auto it = requests_.find({s->vehicle, s->request_id});
        if (it != requests_.end() && rejected_.count({s->vehicle, s->request_id}) == 0) {
          granted_[it->second] = s->vehicle;
        }
      }
    } else {
      for (auto it = granted_.begin(); it != granted_.end();) {
        it = it->second == s->vehicle ? granted_.erase(it) : std::next(it);
      }
    }
  }
}

void Referee::add(Violation v) {
  if (!reported_.insert({v.vehicle, v.against, v.kind}).second) return;
  violations_.push_back(std::move(v));
}

void Referee::judge_lane_change(Time now, const VehicleState& mover, const std::vector<VehicleState>& states) {
  const Params& p = params_;
  const LaneIndex target = mover.target_lane;
  // FCFS: the mover's intent (shown now if it showed none) against every earlier one that contends with it, judged
  // on the states before the move.
  MergeIntent own{mover.id, mover.lane, target, now, true, now};
  if (const auto it = intents_.find(mover.id); it != intents_.end() && it->second.active) own.since = it->second.since;
  const auto before = previous_.find(mover.id);
  const VehicleState& mover_before = before != previous_.end() ? before->second : mover;
  for (const auto& [id, other] : intents_) {
    const auto other_state = previous_.find(id);
    if (other_state == previous_.end() || !holds_priority(other, other_state->second, own, mover_before)) continue;
    if (contend(own, mover_before, other, other_state->second, p)) {
      add({now, mover.id, id, ViolationKind::ignored_priority, "the intent of " + id + " came first"});
    }
  }
  const VehicleState* f2 = nullptr;
  const VehicleState* l2 = nullptr;
  for (const auto& o : states) {
    if (!occupies_lane(o, target) || o.id == mover.id) continue;
    if (o.position_m <= mover.position_m) {
      if (!f2 || o.position_m > f2->position_m) f2 = &o;
    } else if (!l2 || o.position_m < l2->position_m) {
      l2 = &o;
    }
  }
  if (l2) {
    const double d = gap_ahead(mover, *l2, p);
    const double f = forbidden_l2(mover.speed_mps, l2->speed_mps, p).value_or(0.0);
    if (d < f) add({now, mover.id, l2->id, ViolationKind::entered_forbidden_area, metres("F(l2,ego), Eq 5", d, f)});
  }
  if (!f2) return;
  const double d = gap_behind(mover, *f2, p);
  const double f = forbidden_f2(mover.speed_mps, f2->speed_mps, p).value_or(0.0);
  const double fn = negotiable_boundary_f2(mover.speed_mps, f2->speed_mps, p).value_or(0.0);
  if (d < f) {
    add({now, mover.id, f2->id, ViolationKind::entered_forbidden_area, metres("F(f2,ego), Eq 6", d, f)});
  } else if (d < fn) {
    const auto g = granted_.find(f2->id);
    const bool granted = g != granted_.end() && g->second == mover.id;
    if (!granted) {
      add({now, mover.id, f2->id, ViolationKind::entered_negotiable_area, metres("F+N(f2,ego), Eq 7", d, fn)});
    }
  }
}

void Referee::judge_move_in_progress(Time now, const VehicleState& mover, const std::vector<VehicleState>& states) {
  // The mover is the nonowner of f2's forbidden area for the whole move: inside it, the mover is responsible
  // unless f2 closed in by accelerating (judged as f2's violation below).
  const Params& p = params_;
  const VehicleState* f2 = nullptr;
  for (const auto& o : states) {
    if (o.position_m > mover.position_m || !occupies_lane(o, mover.target_lane) || o.id == mover.id) continue;
    if (!f2 || o.position_m > f2->position_m) f2 = &o;
  }
  if (!f2) return;
  // An f2 that moved into the lane behind the mover no earlier than the mover's own move came into the mover's
  // area, not the other way round: its entry is judged as its own lane change.
  const auto f2_start = move_started_at_.find(f2->id);
  const auto mover_start = move_started_at_.find(mover.id);
  if (f2->target_lane != f2->lane && f2_start != move_started_at_.end() && mover_start != move_started_at_.end() &&
      f2_start->second >= mover_start->second) {
    return;
  }
  const bool f2_closing = f2->accel_mps2 > p.accel_tolerance_mps2 && f2->speed_mps > mover.speed_mps;
  const double d = gap_behind(mover, *f2, p);
  const double f = forbidden_f2(mover.speed_mps, f2->speed_mps, p).value_or(0.0);
  if (d < f && !f2_closing) {
    add({now, mover.id, f2->id, ViolationKind::entered_forbidden_area,
         metres("F(f2,ego) during the move, Eq 6", d, f)});
  }
}

std::vector<VehicleState> Referee::one_state_each(const std::vector<VehicleState>& given) const {
  // Keeps the order of `given` (it reaches the order of the collisions found), minus lost vehicles and older
  // duplicates.
  std::map<VehicleId, std::size_t> newest;  // id -> index into given of its newest state
  for (std::size_t i = 0; i < given.size(); ++i) {
    const VehicleState& s = given[i];
    if (lost_ids_.count(s.id) > 0) continue;
    const auto [it, fresh] = newest.emplace(s.id, i);
    if (!fresh && given[it->second].stamp < s.stamp) it->second = i;
  }
  std::vector<VehicleState> out;
  out.reserve(newest.size());
  for (std::size_t i = 0; i < given.size(); ++i) {
    const auto it = newest.find(given[i].id);
    if (it != newest.end() && it->second == i) out.push_back(given[i]);
  }
  return out;
}

bool Referee::vehicle_lost(const VehicleId& id) {
  slots_valid_ = false;  // previous_ loses an entry: the ranks move
  lost_ids_.insert(id);
  intents_.erase(id);  // its intent, if any, contends no more: nobody can tell what it does
  const auto it = previous_.find(id);
  if (it == previous_.end()) return lost_.count(id) > 0;
  lost_[id] = it->second;
  previous_.erase(id);
  return true;
}

void Referee::judge_lost_areas(Time now, const VehicleState& mover, bool starts,
                               const std::vector<VehicleState>& states, const std::vector<VehicleState>& phantoms) {
  // The mover's nearest follower and leader in its target lane, the lost vehicles' phantoms included: only when one
  // of them is a phantom is there a lost owner's area to enter.
  //
  //   target lane   [phantom f2 ->] <--- d ---> [mover's place]   ...   [phantom l2 ->]
  //   origin lane                               [mover]
  const Params& p = params_;
  const LaneIndex target = mover.target_lane;
  const VehicleState* f2 = nullptr;
  const VehicleState* l2 = nullptr;
  bool f2_lost = false;
  bool l2_lost = false;
  auto consider = [&](const VehicleState& o, bool lost) {
    if (!occupies_lane(o, target) || o.id == mover.id) return;
    if (o.position_m <= mover.position_m) {
      if (!f2 || o.position_m > f2->position_m) {
        f2 = &o;
        f2_lost = lost;
      }
    } else if (!l2 || o.position_m < l2->position_m) {
      l2 = &o;
      l2_lost = lost;
    }
  };
  for (const auto& o : states) consider(o, false);
  for (const auto& o : phantoms) consider(o, true);
  const char* when = starts ? "starting a move" : "during the move";
  if (l2 && l2_lost) {
    const double d = gap_ahead(mover, *l2, p);
    const double f = forbidden_l2(mover.speed_mps, l2->speed_mps, p).value_or(0.0);
    if (d < f) {
      add({now, mover.id, l2->id, ViolationKind::entered_lost_area,
           metres((std::string("F(l2,ego) of the lost l2 at its last speed, Eq 5, ") + when).c_str(), d, f)});
    }
  }
  if (f2 && f2_lost) {
    const double d = gap_behind(mover, *f2, p);
    // A move that starts needs the whole F+N free (nobody is there to grant N); one under way, F.
    const double limit = starts ? negotiable_boundary_f2(mover.speed_mps, f2->speed_mps, p).value_or(0.0)
                                : forbidden_f2(mover.speed_mps, f2->speed_mps, p).value_or(0.0);
    if (d < limit) {
      add({now, mover.id, f2->id, ViolationKind::entered_lost_area,
           metres(starts ? "F+N(f2,ego) of the lost f2 at its last speed, Eq 7, starting a move"
                         : "F(f2,ego) of the lost f2 at its last speed, Eq 6, during the move",
                  d, limit)});
    }
  }
}

bool Referee::all_distinct_and_present(const std::vector<VehicleState>& given) {
  same_as_last_ = false;
  if (!lost_ids_.empty()) return false;
  // The same ids in the same order as the last judge() that passed: distinct as they were.
  if (slots_valid_ && given.size() == last_ids_.size() &&
      std::equal(given.begin(), given.end(), last_ids_.begin(),
                 [](const VehicleState& s, const VehicleId& id) { return s.id == id; })) {
    same_as_last_ = true;
    return true;
  }
  ids_scratch_.clear();
  for (const auto& s : given) ids_scratch_.push_back(&s.id);
  std::sort(ids_scratch_.begin(), ids_scratch_.end(), [](const VehicleId* a, const VehicleId* b) { return *a < *b; });
  return std::adjacent_find(ids_scratch_.begin(), ids_scratch_.end(),
                            [](const VehicleId* a, const VehicleId* b) { return *a == *b; }) == ids_scratch_.end();
}

void Referee::judge(Time now, const std::vector<VehicleState>& given) {
  const Params& p = params_;
  // The common case (every experiment step): nothing to drop, no copy made.
  const bool as_given = all_distinct_and_present(given);
  std::vector<VehicleState> filtered;
  if (!as_given) filtered = one_state_each(given);
  const std::vector<VehicleState>& states = as_given ? given : filtered;
  // The lost vehicles where they would be now, had they gone on at their last speeds.
  std::vector<VehicleState> phantoms;
  for (const auto& [id, last] : lost_) {
    VehicleState s = last;
    if (now > s.stamp) s.position_m += s.speed_mps * to_seconds(now - s.stamp);
    s.accel_mps2 = 0.0;
    phantoms.push_back(s);
  }
  // A move starts when a vehicle's target lane differs from its lane and did not at the previous judge().
  std::vector<bool>& started = started_scratch_;
  started.assign(states.size(), false);
  for (std::size_t i = 0; i < states.size(); ++i) {  // every start of this step is known before any move is judged
    const VehicleState& v = states[i];
    if (v.target_lane == v.lane) continue;
    const auto prev = previous_.find(v.id);
    started[i] = prev == previous_.end() || prev->second.target_lane == prev->second.lane;
    if (started[i]) move_started_at_[v.id] = now;
  }
  for (std::size_t i = 0; i < states.size(); ++i) {
    const VehicleState& v = states[i];
    if (started[i]) {
      judge_lane_change(now, v, states);
    } else if (v.target_lane != v.lane) {
      judge_move_in_progress(now, v, states);
    }
    if (v.target_lane != v.lane && !phantoms.empty()) judge_lost_areas(now, v, started[i], states, phantoms);
  }
  // Followers: closing into a leader's forbidden area while accelerating; accelerating into a granted area.
  for (const auto& x : states) {
    if (x.accel_mps2 <= p.accel_tolerance_mps2) continue;
    for (const auto& y : states) {
      if (y.position_m <= x.position_m || !occupies_lane(y, x.lane)) continue;  // x itself, too
      if (x.speed_mps <= y.speed_mps) continue;  // accelerating but not closing in: no area is entered
      const double d = gap_ahead(x, y, p);
      if (d > p.search_horizon_m) continue;
      const auto g = granted_.find(x.id);
      if (g != granted_.end() && g->second == y.id) {
        const double fn = negotiable_boundary_f2(y.speed_mps, x.speed_mps, p).value_or(0.0);
        if (d < fn) add({now, x.id, y.id, ViolationKind::entered_granted_area, metres("granted F+N, Eq 7", d, fn)});
      }
      const double f = forbidden_area(y.speed_mps, x.speed_mps, p.rho_s, p).value_or(0.0);
      if (d < f) add({now, x.id, y.id, ViolationKind::closed_into_forbidden_area, metres("F(leader,f), Eq 1-1", d, f)});
    }
  }
  now_colliding_ = collisions_in(states, now, p, by_position_scratch_, close_scratch_);
  for (const auto& c : now_colliding_) {
    if (!collided_.insert({c.rear, c.front}).second) continue;
    JudgedCollision j{c, std::nullopt};
    for (const auto& v : violations_) {  // in time order: the first violation by either party
      if (v.vehicle == c.rear || v.vehicle == c.front) {
        j.first_violation = v;
        break;
      }
    }
    collisions_.push_back(std::move(j));
  }
  if (same_as_last_) {  // the same vehicles in the same order: their entries by rank, no lookup
    const auto entries = previous_.begin();
    for (std::size_t i = 0; i < states.size(); ++i)
      entries[static_cast<std::ptrdiff_t>(last_slots_[i])].second = states[i];
    return;
  }
  for (const auto& v : states) previous_[v.id] = v;
  slots_valid_ = as_given;
  if (!as_given) return;
  last_ids_.resize(states.size());
  last_slots_.resize(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    last_ids_[i] = states[i].id;
    last_slots_[i] = static_cast<std::size_t>(previous_.find(states[i].id) - previous_.begin());
  }
}

}  // namespace row
