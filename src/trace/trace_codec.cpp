// The project's values <-> the Protobuf records of idl/row/trace.proto, in one place.
#include "trace_codec.hpp"

#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/delimited_message_util.h>

namespace row::trace::codec {
namespace {

constexpr std::int64_t ns(Time t) noexcept { return t.count(); }
constexpr Time time_of(std::int64_t n) noexcept { return Time{n}; }

void put(const VehicleState& v, pb::VehicleState& o) {
  o.set_id(v.id);
  o.set_seq(v.seq);
  o.set_stamp_ns(ns(v.stamp));
  o.set_position_m(v.position_m);
  o.set_lane(v.lane);
  o.set_target_lane(v.target_lane);
  o.set_speed_mps(v.speed_mps);
  o.set_accel_mps2(v.accel_mps2);
  o.set_lateral_progress(v.lateral_progress);
}
void put(const MergeIntent& i, pb::MergeIntent& o) {
  o.set_vehicle(i.vehicle);
  o.set_from_lane(i.from_lane);
  o.set_to_lane(i.to_lane);
  o.set_since_ns(ns(i.since));
  o.set_active(i.active);
  o.set_stamp_ns(ns(i.stamp));
}
void put(const MergeRequest& r, pb::MergeRequest& o) {
  o.set_version(r.version);
  o.set_request_id(r.request_id);
  o.set_from(r.from);
  o.set_to(r.to);
  o.set_target_lane(r.target_lane);
  o.set_sent_at_ns(ns(r.sent_at));
  o.set_gap_m(r.gap_m);
}
void put(const MergeResponse& r, pb::MergeResponse& o) {
  o.set_version(r.version);
  o.set_request_id(r.request_id);
  o.set_from(r.from);
  o.set_to(r.to);
  o.set_decision(static_cast<std::uint32_t>(r.decision));
  o.set_reason(static_cast<std::uint32_t>(r.reason));
  o.set_sent_at_ns(ns(r.sent_at));
}
void put(const MergeStatus& s, pb::MergeStatus& o) {
  o.set_version(s.version);
  o.set_vehicle(s.vehicle);
  o.set_request_id(s.request_id);
  o.set_phase(static_cast<std::uint32_t>(s.phase));
  o.set_reason(static_cast<std::uint32_t>(s.reason));
  o.set_stamp_ns(ns(s.stamp));
}

void put(const Params& p, pb::TraceParams& o) {
  o.set_vehicle_length_m(p.vehicle_length_m);
  o.set_a_max_accel_mps2(p.a_max_accel_mps2);
  o.set_a_min_brake_mps2(p.a_min_brake_mps2);
  o.set_a_max_brake_mps2(p.a_max_brake_mps2);
  o.set_rho_s(p.rho_s);
  o.set_rho_human_s(p.rho_human_s);
  o.set_v_max_mps(p.v_max_mps);
  o.set_feedback_window_ns(ns(p.feedback_window));
  o.set_lateral_duration_s(p.lateral_duration_s);
  o.set_lane_entry_progress(p.lane_entry_progress);
  o.set_accel_tolerance_mps2(p.accel_tolerance_mps2);
  o.set_state_freshness_ns(ns(p.state_freshness));
  o.set_comfort_brake_mps2(p.comfort_brake_mps2);
  o.set_search_horizon_m(p.search_horizon_m);
  o.set_drop_back_speed_delta_mps(p.drop_back_speed_delta_mps);
}
Params get(const pb::TraceParams& o) {
  Params p;
  p.vehicle_length_m = o.vehicle_length_m();
  p.a_max_accel_mps2 = o.a_max_accel_mps2();
  p.a_min_brake_mps2 = o.a_min_brake_mps2();
  p.a_max_brake_mps2 = o.a_max_brake_mps2();
  p.rho_s = o.rho_s();
  p.rho_human_s = o.rho_human_s();
  p.v_max_mps = o.v_max_mps();
  p.feedback_window = time_of(o.feedback_window_ns());
  p.lateral_duration_s = o.lateral_duration_s();
  p.lane_entry_progress = o.lane_entry_progress();
  p.accel_tolerance_mps2 = o.accel_tolerance_mps2();
  p.state_freshness = time_of(o.state_freshness_ns());
  p.comfort_brake_mps2 = o.comfort_brake_mps2();
  p.search_horizon_m = o.search_horizon_m();
  p.drop_back_speed_delta_mps = o.drop_back_speed_delta_mps();
  return p;
}

// Enumerations and versions travel as uint32: range-check before narrowing.
template <typename Enum>
std::optional<Enum> enum_of(std::uint32_t raw, Enum last) noexcept {
  if (raw > static_cast<std::uint32_t>(last)) return std::nullopt;
  return static_cast<Enum>(raw);
}
std::optional<std::uint16_t> version_of(std::uint32_t raw) noexcept {
  if (raw > 0xFFFFu) return std::nullopt;
  return static_cast<std::uint16_t>(raw);
}

std::variant<Message, std::string> get(const pb::VehicleState& o) {
  VehicleState v;
  v.id = o.id();
  v.seq = o.seq();
  v.stamp = time_of(o.stamp_ns());
  v.position_m = o.position_m();
  v.lane = o.lane();
  v.target_lane = o.target_lane();
  v.speed_mps = o.speed_mps();
  v.accel_mps2 = o.accel_mps2();
  v.lateral_progress = o.lateral_progress();
  return Message{v};
}
std::variant<Message, std::string> get(const pb::MergeIntent& o) {
  MergeIntent i;
  i.vehicle = o.vehicle();
  i.from_lane = o.from_lane();
  i.to_lane = o.to_lane();
  i.since = time_of(o.since_ns());
  i.active = o.active();
  i.stamp = time_of(o.stamp_ns());
  return Message{i};
}
std::variant<Message, std::string> get(const pb::MergeRequest& o) {
  MergeRequest r;
  const auto version = version_of(o.version());
  if (!version) return std::string("merge_request: version ") + std::to_string(o.version()) + " does not fit 16 bits";
  r.version = *version;
  r.request_id = o.request_id();
  r.from = o.from();
  r.to = o.to();
  r.target_lane = o.target_lane();
  r.sent_at = time_of(o.sent_at_ns());
  r.gap_m = o.gap_m();
  return Message{r};
}
std::variant<Message, std::string> get(const pb::MergeResponse& o) {
  MergeResponse r;
  const auto version = version_of(o.version());
  const auto decision = enum_of(o.decision(), Decision::reject);
  const auto reason = enum_of(o.reason(), RejectReason::bad_request);
  if (!version) return std::string("merge_response: version ") + std::to_string(o.version()) + " does not fit 16 bits";
  if (!decision) return "merge_response: unknown decision " + std::to_string(o.decision());
  if (!reason) return "merge_response: unknown reject reason " + std::to_string(o.reason());
  r.version = *version;
  r.request_id = o.request_id();
  r.from = o.from();
  r.to = o.to();
  r.decision = *decision;
  r.reason = *reason;
  r.sent_at = time_of(o.sent_at_ns());
  return Message{r};
}
std::variant<Message, std::string> get(const pb::MergeStatus& o) {
  MergeStatus s;
  const auto version = version_of(o.version());
  const auto phase = enum_of(o.phase(), last_merge_phase);
  const auto reason = enum_of(o.reason(), last_status_reason);
  if (!version) return std::string("merge_status: version ") + std::to_string(o.version()) + " does not fit 16 bits";
  if (!phase) return "merge_status: unknown phase " + std::to_string(o.phase());
  if (!reason) return "merge_status: unknown status reason " + std::to_string(o.reason());
  s.version = *version;
  s.vehicle = o.vehicle();
  s.request_id = o.request_id();
  s.phase = *phase;
  s.reason = *reason;
  s.stamp = time_of(o.stamp_ns());
  return Message{s};
}

}  // namespace

pb::TraceRecord header_record(const TraceHeader& h) {
  pb::TraceRecord record;
  pb::TraceHeader& o = *record.mutable_header();
  o.set_schema_version(h.schema_version);
  o.set_scenario(h.scenario);
  o.set_seed(h.seed);
  o.set_vendor(h.vendor);
  o.set_step_ns(ns(h.step));
  o.set_until_ns(ns(h.until));
  for (const TraceVehicle& v : h.vehicles) {
    pb::TraceVehicle& w = *o.add_vehicles();
    w.set_id(v.id);
    w.set_role(v.role);
    w.set_lane(v.lane);
    w.set_target_lane(v.target_lane);
    w.set_strategy(v.strategy);
    w.set_responder(v.responder);
  }
  put(h.params, *o.mutable_params());
  return record;
}

pb::TraceRecord entry_record(std::int64_t step, const Message& message) {
  pb::TraceRecord record;
  pb::TraceEntry& o = *record.mutable_entry();
  o.set_step(step);
  if (const auto* v = std::get_if<VehicleState>(&message)) put(*v, *o.mutable_vehicle_state());
  if (const auto* i = std::get_if<MergeIntent>(&message)) put(*i, *o.mutable_merge_intent());
  if (const auto* r = std::get_if<MergeRequest>(&message)) put(*r, *o.mutable_merge_request());
  if (const auto* r = std::get_if<MergeResponse>(&message)) put(*r, *o.mutable_merge_response());
  if (const auto* s = std::get_if<MergeStatus>(&message)) put(*s, *o.mutable_merge_status());
  return record;
}

pb::TraceRecord footer_record(const std::vector<TraceEvent>& events) {
  pb::TraceRecord record;
  pb::TraceFooter& o = *record.mutable_footer();
  for (const TraceEvent& e : events) {
    pb::TraceEvent& w = *o.add_events();
    w.set_time_ns(ns(e.time));
    w.set_kind(e.kind);
    w.set_vehicle(e.vehicle);
    w.set_other(e.other);
    w.set_detail(e.detail);
  }
  return record;
}

std::variant<TraceHeader, std::string> from_proto(const pb::TraceHeader& o) {
  TraceHeader h;
  h.schema_version = o.schema_version();
  if (h.schema_version != schema_version) {
    return "unknown schema_version " + std::to_string(h.schema_version) + " (this reader knows " +
           std::to_string(schema_version) + ")";
  }
  if (!o.has_params()) return std::string("header without params");
  h.scenario = o.scenario();
  h.seed = o.seed();
  h.vendor = o.vendor();
  h.step = time_of(o.step_ns());
  h.until = time_of(o.until_ns());
  h.vehicles.reserve(static_cast<std::size_t>(o.vehicles_size()));
  for (const pb::TraceVehicle& w : o.vehicles()) {
    h.vehicles.push_back(TraceVehicle{w.id(), w.role(), w.lane(), w.target_lane(), w.strategy(), w.responder()});
  }
  h.params = get(o.params());
  if (auto problem = check(h)) return *problem;
  return h;
}

std::variant<TraceEntry, std::string> from_proto(const pb::TraceEntry& o) {
  std::variant<Message, std::string> m = std::string("entry without a message");
  switch (o.message_case()) {
    case pb::TraceEntry::kVehicleState: m = get(o.vehicle_state()); break;
    case pb::TraceEntry::kMergeIntent: m = get(o.merge_intent()); break;
    case pb::TraceEntry::kMergeRequest: m = get(o.merge_request()); break;
    case pb::TraceEntry::kMergeResponse: m = get(o.merge_response()); break;
    case pb::TraceEntry::kMergeStatus: m = get(o.merge_status()); break;
    case pb::TraceEntry::MESSAGE_NOT_SET: break;
  }
  if (auto* problem = std::get_if<std::string>(&m)) return std::move(*problem);
  TraceEntry entry{o.step(), std::get<Message>(std::move(m))};
  if (auto problem = check(entry.first, entry.second)) return *problem;
  return entry;
}

std::variant<std::vector<TraceEvent>, std::string> from_proto(const pb::TraceFooter& o) {
  std::vector<TraceEvent> events;
  events.reserve(static_cast<std::size_t>(o.events_size()));
  for (const pb::TraceEvent& w : o.events()) {
    TraceEvent e{time_of(w.time_ns()), w.kind(), w.vehicle(), w.other(), w.detail()};
    if (auto problem = check(e)) return "event " + std::to_string(events.size()) + ": " + *problem;
    events.push_back(std::move(e));
  }
  return events;
}

std::string delimited(const pb::TraceRecord& record) {
  std::string out;
  {
    google::protobuf::io::StringOutputStream stream(&out);
    google::protobuf::util::SerializeDelimitedToZeroCopyStream(record, &stream);
  }
  return out;
}

}  // namespace row::trace::codec
