#include "row/vehicle/fcfs.hpp"

#include <cmath>
#include <vector>

#include "row/model/areas.hpp"

namespace row {
namespace {

bool moving(const VehicleState& s) noexcept { return s.target_lane != s.lane; }

}  // namespace

bool precedes(const MergeIntent& a, const MergeIntent& b) noexcept {
  if (a.since != b.since) return a.since < b.since;
  return a.vehicle < b.vehicle;
}

bool holds_priority(const MergeIntent& a, const VehicleState& sa, const MergeIntent& b,
                    const VehicleState& sb) noexcept {
  if (a.from_lane == b.from_lane && sa.position_m != sb.position_m) return sa.position_m > sb.position_m;
  return precedes(a, b);
}

bool contend(const MergeIntent& a, const VehicleState& sa, const MergeIntent& b, const VehicleState& sb,
             const Params& p) noexcept {
  if (!a.active || !b.active || a.vehicle == b.vehicle) return false;
  if (a.to_lane != b.to_lane) return false;
  if (moving(sa) || moving(sb)) return false;
  const VehicleState& front = sa.position_m >= sb.position_m ? sa : sb;
  const VehicleState& rear = sa.position_m >= sb.position_m ? sb : sa;
  const double d = front.position_m - p.vehicle_length_m - rear.position_m;
  const auto boundary = negotiable_boundary_f2(front.speed_mps, rear.speed_mps, p);
  // Speeds out of range have no area: treat them as contending, the cautious reading.
  return !boundary || d < *boundary;
}

const char* to_string(FcfsOutcome o) noexcept {
  switch (o) {
    case FcfsOutcome::clear: return "clear";
    case FcfsOutcome::yield: return "yield";
    case FcfsOutcome::contended: return "contended";
  }
  return "unknown";
}

FcfsVerdict judge_fcfs(const MergeIntent& own, const VehicleState& ego, const IntentBoard& board,
                       const Perception& perceived, const Params& p) {
  FcfsVerdict v;
  std::vector<const MergeIntent*> rivals;
  for (const auto& [id, intent] : board) {
    const auto it = perceived.find(id);
    if (it == perceived.end() || it->second.lost) continue;
    if (contend(own, ego, intent, it->second.state, p)) rivals.push_back(&intent);
  }
  v.contenders = rivals.size();
  for (const MergeIntent* r : rivals) {
    if (holds_priority(*r, perceived.at(r->vehicle).state, own, ego)) ++v.rank;
  }
  if (rivals.size() >= 2) {
    v.outcome = FcfsOutcome::contended;
  } else if (rivals.size() == 1 && v.rank == 1) {
    v.outcome = FcfsOutcome::yield;
    v.winner = rivals.front()->vehicle;
  }
  return v;
}

}  // namespace row
