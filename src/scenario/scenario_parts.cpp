#include "scenario_parts.hpp"

#include <cmath>
#include <set>

#include "row/model/areas.hpp"

namespace row::scenario::detail {
namespace {

bool probability(double x) { return std::isfinite(x) && x >= 0.0 && x <= 1.0; }
bool time_ok(double s) { return std::isfinite(s) && s >= 0.0 && s <= 3600.0; }

template <typename Field>
std::vector<VehicleId> ids(const Field& f) {
  return {f.begin(), f.end()};
}

}  // namespace

std::optional<std::string> fault_of(const pb::Fault& in, const Params& p, FaultSetup& out) {
  const int kind = static_cast<int>(in.kind());
  if (kind < 0 || kind > static_cast<int>(last_fault_kind)) return "unknown fault kind " + std::to_string(kind);
  out.kind = static_cast<FaultKind>(kind);
  if (!time_ok(in.start_after_s())) return "fault start_after_s must lie in [0, 3600]";
  out.start_after = from_seconds(in.start_after_s());
  if (in.has_accel_mps2()) {
    if (!(std::isfinite(in.accel_mps2()) && in.accel_mps2() >= 0.0 && in.accel_mps2() <= p.a_max_accel_mps2)) {
      return "fault accel_mps2 must lie in [0, a_max_accel]";
    }
    out.accel_mps2 = in.accel_mps2();
  }
  out.up_to_speed_mps = in.has_up_to_speed_mps() ? in.up_to_speed_mps() : p.v_max_mps;
  if (!speed_in_range(out.up_to_speed_mps, p)) return "fault up_to_speed_mps must lie in [0, v_max]";
  out.target_lane = in.target_lane();
  if (out.kind == FaultKind::merge_without_negotiation && (out.target_lane < 0 || out.target_lane > 3)) {
    return "fault target_lane must be a lane L0..L3";
  }
  if (in.has_delay_s()) {
    if (!time_ok(in.delay_s())) return "fault delay_s must lie in [0, 3600]";
    out.delay = from_seconds(in.delay_s());
  }
  out.forge = in.forge();
  return std::nullopt;
}

std::optional<std::string> channel_fault_of(const pb::ChannelFault& in, ChannelFaults& out) {
  if (!probability(in.drop()) || !probability(in.duplicate()) || !probability(in.reorder())) {
    return "channel fault probabilities must lie in [0, 1]";
  }
  if (!time_ok(in.delay_s())) return "channel fault delay_s must lie in [0, 3600]";
  TopicFaults f;
  f.drop = in.drop();
  f.duplicate = in.duplicate();
  f.reorder = in.reorder();
  f.delay = from_seconds(in.delay_s());
  if (in.topic() == "*") {
    for (auto& t : out.topics) t = f;
    return std::nullopt;
  }
  const auto topic = faultable_topic(in.topic());
  if (!topic) {
    return "channel fault topic '" + in.topic() +
           "' is not vehicle_state, merge_intent, merge_request, merge_response, merge_status or *";
  }
  out.of(*topic) = f;
  return std::nullopt;
}

Expectations expectations_of(const pb::Expect& in) {
  Expectations e;
  e.completes = ids(in.completes());
  e.stays = ids(in.stays());
  e.returns = ids(in.returns());
  e.innocent = ids(in.innocent());
  e.never_started = ids(in.never_started());
  e.lost = ids(in.lost());
  for (const auto& b : in.blamed()) e.blamed.push_back({b.vehicle(), b.against(), b.kind()});
  for (const auto& s : in.statuses()) e.statuses.push_back({s.vehicle(), s.phase(), s.reason()});
  if (in.has_collisions()) e.collisions = in.collisions();
  return e;
}

std::vector<std::string> unknown_ids(const Expectations& e, const Plan& plan) {
  std::set<VehicleId> known;
  for (const auto& v : plan.vehicles) known.insert(v.setup.id);
  std::vector<std::string> out;
  auto check = [&](const VehicleId& id) {
    if (!id.empty() && known.count(id) == 0) out.push_back(id);
  };
  for (const auto* list : {&e.completes, &e.stays, &e.returns, &e.innocent, &e.never_started, &e.lost}) {
    for (const auto& id : *list) check(id);
  }
  for (const auto& b : e.blamed) {
    check(b.vehicle);
    check(b.against);
  }
  for (const auto& s : e.statuses) check(s.vehicle);
  return out;
}

}  // namespace row::scenario::detail
