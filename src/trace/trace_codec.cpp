// The project's values <-> the Protobuf records of idl/row/trace.proto, in one place.
#include "trace_codec.hpp"

#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/delimited_message_util.h>

#include <type_traits>

#include "row/protocol/message_fields.hpp"

namespace row::trace::codec {
namespace {

constexpr std::int64_t ns(Time t) noexcept { return t.count(); }
constexpr Time time_of(std::int64_t n) noexcept { return Time{n}; }

// A field of the table (row/protocol/message_fields.hpp) into its record: strings as they are, everything else as
// the number it travels as (enumerations and versions widen to the record's uint32).
const std::string& out(const std::string& s) noexcept { return s; }
template <typename T, std::enable_if_t<!std::is_same_v<T, std::string>, int> = 0>
auto out(T v) noexcept {
  return as_number(v);
}

#define ROW_TO_TRACE(member, wire, trace) o.set_##trace(out(v.member));
#define ROW_DEFINE_PUT(T) \
  void put(const T& v, pb::T& o) { ROW_FIELDS_##T(ROW_TO_TRACE) }
ROW_TRACED_MESSAGES(ROW_DEFINE_PUT)
#undef ROW_DEFINE_PUT
#undef ROW_TO_TRACE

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

// A field of a record into the table's member. Enumerations and versions travel as uint32: range-checked before
// narrowing. @return false (and `why`) for a number out of range.
struct EnumLimit {
  std::uint32_t last;
  const char* label;
};
constexpr EnumLimit limit_of(Decision) noexcept { return {static_cast<std::uint32_t>(Decision::reject), "decision"}; }
constexpr EnumLimit limit_of(RejectReason) noexcept {
  return {static_cast<std::uint32_t>(RejectReason::bad_request), "reject reason"};
}
constexpr EnumLimit limit_of(EchoAnswer) noexcept {
  return {static_cast<std::uint32_t>(last_echo_answer), "echo answer"};
}
constexpr EnumLimit limit_of(MergePhase) noexcept { return {static_cast<std::uint32_t>(last_merge_phase), "phase"}; }
constexpr EnumLimit limit_of(StatusReason) noexcept {
  return {static_cast<std::uint32_t>(last_status_reason), "status reason"};
}

/// The short topic name of T's records ("merge_request"), for errors.
template <typename T>
const char* short_topic() noexcept {
  return topic_name(topic_of(Message{std::in_place_type<T>})) + 4;  // past "row_"
}

/// The name of the record being read, asked for only when a field is refused.
using TopicName = const char* (*)() noexcept;

bool in(std::string& member, const std::string& o, TopicName, std::string&) {
  member = o;
  return true;
}
template <typename T, typename O, std::enable_if_t<!std::is_same_v<T, std::string>, int> = 0>
bool in(T& member, O o, TopicName topic, std::string& why) {
  if constexpr (std::is_enum_v<T>) {
    if (o > limit_of(T{}).last) {
      why = std::string(topic()) + ": unknown " + limit_of(T{}).label + " " + std::to_string(o);
      return false;
    }
  } else if constexpr (std::is_same_v<T, std::uint16_t>) {
    if (o > 0xFFFFu) {
      why = std::string(topic()) + ": version " + std::to_string(o) + " does not fit 16 bits";
      return false;
    }
  }
  member = from_number<T>(o);
  return true;
}

#define ROW_FROM_TRACE(member, wire, trace) \
  if (!in(v.member, o.trace(), &short_topic<std::decay_t<decltype(v)>>, why)) return why;
#define ROW_DEFINE_GET(T)                                  \
  std::variant<Message, std::string> get(const pb::T& o) { \
    T v;                                                   \
    std::string why;                                       \
    ROW_FIELDS_##T(ROW_FROM_TRACE) return Message{v};      \
  }
ROW_TRACED_MESSAGES(ROW_DEFINE_GET)
#undef ROW_DEFINE_GET
#undef ROW_FROM_TRACE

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
