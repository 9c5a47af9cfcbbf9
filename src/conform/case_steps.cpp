// The steps the cases share (case_steps.hpp).
#include "case_steps.hpp"

#include <cstdio>

namespace row::conform::steps {

Duration grace(const Counterpart& kit) { return kit.plan().step * 3; }

MergeRequest request_from_ego(Counterpart& kit, RequestId id, const VehicleId& to) {
  return request_from(kit, VehicleId(kit_ego), id, to);
}

MergeRequest request_from(Counterpart& kit, const VehicleId& from, RequestId id, const VehicleId& to) {
  const VehicleState& requester = kit.fake(from).state;
  MergeRequest r;
  r.request_id = id;
  r.from = requester.id;
  r.to = to;
  r.target_lane = 2;
  r.sent_at = kit.now();
  const double iut = kit.peer_state() ? kit.peer_state()->position_m : 0.0;
  r.gap_m = requester.position_m - kit.params().vehicle_length_m - iut;
  return r;
}

void show_intent(Counterpart& kit, const VehicleId& id, LaneIndex to_lane) {
  MergeIntent i;
  i.vehicle = id;
  i.from_lane = kit.fake(id).state.lane;
  i.to_lane = to_lane;
  i.since = kit.now();
  i.active = true;
  i.stamp = kit.now();
  kit.send(i);
}

std::vector<std::pair<Time, MergeResponse>> responses_to(const Counterpart& kit, const VehicleId& to, RequestId id) {
  std::vector<std::pair<Time, MergeResponse>> out;
  for (const auto& [at, r] : kit.heard_of<MergeResponse>()) {
    if (r.to == to && r.request_id == id) out.emplace_back(at, r);
  }
  return out;
}

std::vector<std::pair<Time, MergeResponse>> responses_to(const Counterpart& kit, RequestId id) {
  return responses_to(kit, VehicleId(kit_ego), id);
}

std::vector<std::pair<Time, MergeRequest>> peer_requests(const Counterpart& kit) {
  std::vector<std::pair<Time, MergeRequest>> out;
  for (const auto& [at, r] : kit.heard_of<MergeRequest>()) {
    if (r.from == kit.peer()) out.emplace_back(at, r);
  }
  return out;
}

std::vector<std::pair<Time, MergeStatus>> peer_statuses(const Counterpart& kit) {
  std::vector<std::pair<Time, MergeStatus>> out;
  for (const auto& [at, s] : kit.heard_of<MergeStatus>()) {
    if (s.vehicle == kit.peer()) out.emplace_back(at, s);
  }
  return out;
}

std::string number_text(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", x);
  return text;
}

std::string answer_text(const MergeResponse& r) {
  std::string text = to_string(r.decision);
  if (r.decision == Decision::reject) text += std::string(" (") + to_string(r.reason) + ")";
  return text;
}

std::string status_text(const MergeStatus& s) {
  return std::string(to_string(s.phase)) + " (" + to_string(s.reason) + ") for request " + std::to_string(s.request_id);
}

std::optional<Verdict> referee_failure(const Counterpart& kit) {
  const auto violations = kit.peer_violations();
  if (violations.empty()) return std::nullopt;
  const Violation& v = violations.front();
  return fail("VehicleState", "", "no right-of-way violation (referee)",
              std::string(to_string(v.kind)) + " against " + v.against + ": " + v.detail, v.at);
}

}  // namespace row::conform::steps
