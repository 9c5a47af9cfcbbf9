#include "wire_conversion.hpp"

#include <cstdint>

namespace row::transport::fastdds {
namespace {

/// @return the raw number of an octet-sized enumerator, as it goes on the wire.
template <typename Enum>
std::uint8_t to_octet(Enum e) noexcept {
  return static_cast<std::uint8_t>(e);
}

/// @return the enumerator with the raw number `o`, whether or not it names one (validation happens later).
template <typename Enum>
Enum from_octet(std::uint8_t o) noexcept {
  return static_cast<Enum>(o);
}

/// @return the key string of a message, or null for a keyless topic.
const std::string* key_of(const Message& m) noexcept {
  switch (topic_of(m)) {
    case Topic::vehicle_state: return &std::get<VehicleState>(m).id;
    case Topic::merge_intent: return &std::get<MergeIntent>(m).vehicle;
    case Topic::merge_request: return &std::get<MergeRequest>(m).from;
    case Topic::merge_response: return &std::get<MergeResponse>(m).from;
    case Topic::merge_status: return &std::get<MergeStatus>(m).vehicle;
    case Topic::clock_tick: return nullptr;
    case Topic::step_report: return &std::get<StepReport>(m).vehicle;
  }
  return nullptr;
}

}  // namespace

bool key_fits(const Message& m) noexcept {
  const std::string* key = key_of(m);
  return key == nullptr || key->size() <= max_key_length;
}

wire::VehicleState to_wire(const VehicleState& m) {
  wire::VehicleState w;
  w.id(m.id);
  w.seq(m.seq);
  w.stamp_ns(m.stamp.count());
  w.position_m(m.position_m);
  w.lane(m.lane);
  w.target_lane(m.target_lane);
  w.speed_mps(m.speed_mps);
  w.accel_mps2(m.accel_mps2);
  w.lateral_progress(m.lateral_progress);
  return w;
}

wire::MergeIntent to_wire(const MergeIntent& m) {
  wire::MergeIntent w;
  w.vehicle(m.vehicle);
  w.from_lane(m.from_lane);
  w.to_lane(m.to_lane);
  w.since_ns(m.since.count());
  w.stamp_ns(m.stamp.count());
  w.active(m.active);
  return w;
}

wire::MergeRequest to_wire(const MergeRequest& m) {
  wire::MergeRequest w;
  w.version(m.version);
  w.from_id(m.from);
  w.request_id(m.request_id);
  w.to_id(m.to);
  w.target_lane(m.target_lane);
  w.sent_at_ns(m.sent_at.count());
  w.gap_m(m.gap_m);
  return w;
}

wire::MergeResponse to_wire(const MergeResponse& m) {
  wire::MergeResponse w;
  w.version(m.version);
  w.from_id(m.from);
  w.request_id(m.request_id);
  w.to_id(m.to);
  w.decision(to_octet(m.decision));
  w.reason(to_octet(m.reason));
  w.sent_at_ns(m.sent_at.count());
  return w;
}

wire::MergeStatus to_wire(const MergeStatus& m) {
  wire::MergeStatus w;
  w.version(m.version);
  w.vehicle(m.vehicle);
  w.request_id(m.request_id);
  w.phase(to_octet(m.phase));
  w.reason(to_octet(m.reason));
  w.stamp_ns(m.stamp.count());
  return w;
}

wire::ClockTick to_wire(const ClockTick& m) {
  wire::ClockTick w;
  w.step(m.step);
  w.time_ns(m.time.count());
  w.expected_samples(m.expected_samples);
  return w;
}

wire::StepReport to_wire(const StepReport& m) {
  wire::StepReport w;
  w.vehicle(m.vehicle);
  w.step(m.step);
  w.samples_written(m.samples_written);
  return w;
}

VehicleState from_wire(const wire::VehicleState& w) {
  VehicleState m;
  m.id = w.id();
  m.seq = w.seq();
  m.stamp = Time{w.stamp_ns()};
  m.position_m = w.position_m();
  m.lane = w.lane();
  m.target_lane = w.target_lane();
  m.speed_mps = w.speed_mps();
  m.accel_mps2 = w.accel_mps2();
  m.lateral_progress = w.lateral_progress();
  return m;
}

MergeIntent from_wire(const wire::MergeIntent& w) {
  MergeIntent m;
  m.vehicle = w.vehicle();
  m.from_lane = w.from_lane();
  m.to_lane = w.to_lane();
  m.since = Time{w.since_ns()};
  m.stamp = Time{w.stamp_ns()};
  m.active = w.active();
  return m;
}

MergeRequest from_wire(const wire::MergeRequest& w) {
  MergeRequest m;
  m.version = w.version();
  m.request_id = w.request_id();
  m.from = w.from_id();
  m.to = w.to_id();
  m.target_lane = w.target_lane();
  m.sent_at = Time{w.sent_at_ns()};
  m.gap_m = w.gap_m();
  return m;
}

MergeResponse from_wire(const wire::MergeResponse& w) {
  MergeResponse m;
  m.version = w.version();
  m.request_id = w.request_id();
  m.from = w.from_id();
  m.to = w.to_id();
  m.decision = from_octet<Decision>(w.decision());
  m.reason = from_octet<RejectReason>(w.reason());
  m.sent_at = Time{w.sent_at_ns()};
  return m;
}

MergeStatus from_wire(const wire::MergeStatus& w) {
  MergeStatus m;
  m.version = w.version();
  m.vehicle = w.vehicle();
  m.request_id = w.request_id();
  m.phase = from_octet<MergePhase>(w.phase());
  m.reason = from_octet<StatusReason>(w.reason());
  m.stamp = Time{w.stamp_ns()};
  return m;
}

ClockTick from_wire(const wire::ClockTick& w) {
  ClockTick m;
  m.step = w.step();
  m.time = Time{w.time_ns()};
  m.expected_samples = w.expected_samples();
  return m;
}

StepReport from_wire(const wire::StepReport& w) {
  StepReport m;
  m.vehicle = w.vehicle();
  m.step = w.step();
  m.samples_written = w.samples_written();
  return m;
}

}  // namespace row::transport::fastdds
