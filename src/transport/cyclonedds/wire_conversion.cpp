#include "cyclonedds/wire_conversion.hpp"

#include <cstdint>
#include <string>
#include <variant>

namespace row::transport::cyclonedds {
namespace {

/// @return s's characters as the char* the generated C types use; dds_write only reads through it.
char* borrow(const std::string& s) noexcept { return const_cast<char*>(s.c_str()); }

/// @return a copy of a received C string; "" for a null pointer.
std::string copy(const char* s) { return s != nullptr ? std::string{s} : std::string{}; }

/// @return t as integer nanoseconds for the wire.
std::int64_t to_ns(Time t) noexcept { return static_cast<std::int64_t>(t.count()); }

/// @return wire nanoseconds as a Time.
Time from_ns(std::int64_t ns) noexcept { return Time{ns}; }

/// @return true when s holds no '\0' (it would end the C string early).
bool no_nul(const std::string& s) noexcept { return s.find('\0') == std::string::npos; }

}  // namespace

row_wire_VehicleState to_wire(const VehicleState& v) noexcept {
  row_wire_VehicleState w{};
  w.id = borrow(v.id);
  w.seq = v.seq;
  w.stamp_ns = to_ns(v.stamp);
  w.position_m = v.position_m;
  w.lane = v.lane;
  w.target_lane = v.target_lane;
  w.speed_mps = v.speed_mps;
  w.accel_mps2 = v.accel_mps2;
  w.lateral_progress = v.lateral_progress;
  return w;
}

row_wire_MergeIntent to_wire(const MergeIntent& v) noexcept {
  row_wire_MergeIntent w{};
  w.vehicle = borrow(v.vehicle);
  w.from_lane = v.from_lane;
  w.to_lane = v.to_lane;
  w.since_ns = to_ns(v.since);
  w.stamp_ns = to_ns(v.stamp);
  w.active = v.active;
  return w;
}

row_wire_MergeRequest to_wire(const MergeRequest& v) noexcept {
  row_wire_MergeRequest w{};
  w.version = v.version;
  w.from_id = borrow(v.from);
  w.request_id = v.request_id;
  w.to_id = borrow(v.to);
  w.target_lane = v.target_lane;
  w.sent_at_ns = to_ns(v.sent_at);
  w.gap_m = v.gap_m;
  return w;
}

row_wire_MergeResponse to_wire(const MergeResponse& v) noexcept {
  row_wire_MergeResponse w{};
  w.version = v.version;
  w.from_id = borrow(v.from);
  w.request_id = v.request_id;
  w.to_id = borrow(v.to);
  w.decision = static_cast<std::uint8_t>(v.decision);
  w.reason = static_cast<std::uint8_t>(v.reason);
  w.sent_at_ns = to_ns(v.sent_at);
  return w;
}

row_wire_MergeStatus to_wire(const MergeStatus& v) noexcept {
  row_wire_MergeStatus w{};
  w.version = v.version;
  w.vehicle = borrow(v.vehicle);
  w.request_id = v.request_id;
  w.phase = static_cast<std::uint8_t>(v.phase);
  w.reason = static_cast<std::uint8_t>(v.reason);
  w.stamp_ns = to_ns(v.stamp);
  return w;
}

row_wire_ClockTick to_wire(const ClockTick& v) noexcept {
  row_wire_ClockTick w{};
  w.step = v.step;
  w.time_ns = to_ns(v.time);
  w.expected_samples = v.expected_samples;
  return w;
}

row_wire_StepReport to_wire(const StepReport& v) noexcept {
  row_wire_StepReport w{};
  w.vehicle = borrow(v.vehicle);
  w.step = v.step;
  w.samples_written = v.samples_written;
  return w;
}

VehicleState from_wire(const row_wire_VehicleState& w) {
  VehicleState v;
  v.id = copy(w.id);
  v.seq = w.seq;
  v.stamp = from_ns(w.stamp_ns);
  v.position_m = w.position_m;
  v.lane = w.lane;
  v.target_lane = w.target_lane;
  v.speed_mps = w.speed_mps;
  v.accel_mps2 = w.accel_mps2;
  v.lateral_progress = w.lateral_progress;
  return v;
}

MergeIntent from_wire(const row_wire_MergeIntent& w) {
  MergeIntent v;
  v.vehicle = copy(w.vehicle);
  v.from_lane = w.from_lane;
  v.to_lane = w.to_lane;
  v.since = from_ns(w.since_ns);
  v.stamp = from_ns(w.stamp_ns);
  v.active = w.active;
  return v;
}

MergeRequest from_wire(const row_wire_MergeRequest& w) {
  MergeRequest v;
  v.version = w.version;
  v.from = copy(w.from_id);
  v.request_id = w.request_id;
  v.to = copy(w.to_id);
  v.target_lane = w.target_lane;
  v.sent_at = from_ns(w.sent_at_ns);
  v.gap_m = w.gap_m;
  return v;
}

MergeResponse from_wire(const row_wire_MergeResponse& w) {
  MergeResponse v;
  v.version = w.version;
  v.from = copy(w.from_id);
  v.request_id = w.request_id;
  v.to = copy(w.to_id);
  v.decision = static_cast<Decision>(w.decision);  // raw number: validation checks the range
  v.reason = static_cast<RejectReason>(w.reason);  // raw number: validation checks the range
  v.sent_at = from_ns(w.sent_at_ns);
  return v;
}

MergeStatus from_wire(const row_wire_MergeStatus& w) {
  MergeStatus v;
  v.version = w.version;
  v.vehicle = copy(w.vehicle);
  v.request_id = w.request_id;
  v.phase = static_cast<MergePhase>(w.phase);      // raw number: validation checks the range
  v.reason = static_cast<StatusReason>(w.reason);  // raw number: validation checks the range
  v.stamp = from_ns(w.stamp_ns);
  return v;
}

ClockTick from_wire(const row_wire_ClockTick& w) {
  ClockTick v;
  v.step = w.step;
  v.time = from_ns(w.time_ns);
  v.expected_samples = w.expected_samples;
  return v;
}

StepReport from_wire(const row_wire_StepReport& w) {
  StepReport v;
  v.vehicle = copy(w.vehicle);
  v.step = w.step;
  v.samples_written = w.samples_written;
  return v;
}

bool wire_can_carry(const Message& message) noexcept {
  struct Check {
    bool operator()(const VehicleState& v) const noexcept { return no_nul(v.id); }
    bool operator()(const MergeIntent& v) const noexcept { return no_nul(v.vehicle); }
    bool operator()(const MergeRequest& v) const noexcept { return no_nul(v.from) && no_nul(v.to); }
    bool operator()(const MergeResponse& v) const noexcept { return no_nul(v.from) && no_nul(v.to); }
    bool operator()(const MergeStatus& v) const noexcept { return no_nul(v.vehicle); }
    bool operator()(const ClockTick&) const noexcept { return true; }
    bool operator()(const StepReport& v) const noexcept { return no_nul(v.vehicle); }
  };
  return std::visit(Check{}, message);
}

const dds_topic_descriptor_t* descriptor_of(Topic t) noexcept {
  switch (t) {
    case Topic::vehicle_state: return &row_wire_VehicleState_desc;
    case Topic::merge_intent: return &row_wire_MergeIntent_desc;
    case Topic::merge_request: return &row_wire_MergeRequest_desc;
    case Topic::merge_response: return &row_wire_MergeResponse_desc;
    case Topic::merge_status: return &row_wire_MergeStatus_desc;
    case Topic::clock_tick: return &row_wire_ClockTick_desc;
    case Topic::step_report: return &row_wire_StepReport_desc;
  }
  return nullptr;
}

dds_return_t write_message(dds_entity_t writer, const Message& message) noexcept {
  return std::visit(
      [writer](const auto& value) noexcept -> dds_return_t {
        const auto wire = to_wire(value);
        return dds_write(writer, &wire);
      },
      message);
}

Message message_from_sample(Topic t, const void* sample) {
  switch (t) {
    case Topic::vehicle_state: return from_wire(*static_cast<const row_wire_VehicleState*>(sample));
    case Topic::merge_intent: return from_wire(*static_cast<const row_wire_MergeIntent*>(sample));
    case Topic::merge_request: return from_wire(*static_cast<const row_wire_MergeRequest*>(sample));
    case Topic::merge_response: return from_wire(*static_cast<const row_wire_MergeResponse*>(sample));
    case Topic::merge_status: return from_wire(*static_cast<const row_wire_MergeStatus*>(sample));
    case Topic::clock_tick: return from_wire(*static_cast<const row_wire_ClockTick*>(sample));
    case Topic::step_report: return from_wire(*static_cast<const row_wire_StepReport*>(sample));
  }
  return Message{};  // unreachable: the backend makes readers for the enumerators above only
}

VehicleId vehicle_state_key(const void* sample) { return copy(static_cast<const row_wire_VehicleState*>(sample)->id); }

}  // namespace row::transport::cyclonedds
