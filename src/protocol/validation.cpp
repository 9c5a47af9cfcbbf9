#include "row/protocol/validation.hpp"

#include <cmath>

namespace row {
namespace {

using Check = std::optional<Refusal>;

Check check_id(const std::string& id, const ValidationLimits& l) {
  return valid_vehicle_id(id, l.max_id_length) ? Check{} : Refusal::bad_id;
}

Check check_number(double x, double lo, double hi) {
  if (!std::isfinite(x)) return Refusal::not_finite;
  if (x < lo || x > hi) return Refusal::out_of_range;
  return {};
}

Check check_lane(LaneIndex lane, const ValidationLimits& l) {
  return (lane >= 0 && lane < l.lane_count) ? Check{} : Refusal::unknown_lane;
}

// Nothing is stamped before the run's epoch (time 0): traces refuse such times, so the seam does too.
Check check_epoch(Time t) { return t < Time{} ? Check{Refusal::stamp_too_old} : Check{}; }

Check check_stamp(Time stamp, Time now, const ValidationLimits& l) {
  if (check_epoch(stamp)) return Refusal::stamp_too_old;
  if (stamp > now + l.max_future) return Refusal::stamp_in_future;
  if (stamp < now - l.max_age) return Refusal::stamp_too_old;
  return {};
}

Check check_version(std::uint16_t version) { return version == protocol_version ? Check{} : Refusal::bad_version; }

// 0 means "no request" in statuses and stances, so no request and no response may carry it.
Check check_request_id(RequestId id) { return id == 0 ? Check{Refusal::out_of_range} : Check{}; }

// The first refusal of a list of checks, in order.
Check first(std::initializer_list<Check> checks) {
  for (const auto& c : checks) {
    if (c) return c;
  }
  return {};
}

// A stance names ids only beside what they are for: a grant beside its request, an echo beside its request and its
// answer; a vehicle that does not negotiate shows none; nobody grants to or echoes itself.
Check check_stance(const VehicleState& m, const ValidationLimits& l) {
  const bool answer_known = static_cast<std::uint8_t>(m.echo_answer) <= static_cast<std::uint8_t>(last_echo_answer);
  const bool reason_known =
      static_cast<std::uint8_t>(m.echo_reason) <= static_cast<std::uint8_t>(RejectReason::bad_request);
  if (!answer_known || !reason_known) return Refusal::unknown_enum;
  if (!m.grant_to.empty() && !valid_vehicle_id(m.grant_to, l.max_id_length)) return Refusal::bad_id;
  if (!m.echo_to.empty() && !valid_vehicle_id(m.echo_to, l.max_id_length)) return Refusal::bad_id;
  if (m.grant_to == m.id || m.echo_to == m.id) return Refusal::self_addressed;
  const bool grant_whole = m.grant_to.empty() == (m.grant_request == 0);
  const bool echo_whole =
      m.echo_to.empty() ? m.echo_request == 0 && m.echo_answer == EchoAnswer::none : m.echo_answer != EchoAnswer::none;
  const bool reason_fits = m.echo_answer == EchoAnswer::reject || m.echo_reason == RejectReason::none;
  const bool stance_allowed = m.negotiates || (m.grant_to.empty() && m.echo_to.empty());
  return grant_whole && echo_whole && reason_fits && stance_allowed ? Check{} : Refusal::bad_stance;
}

Check check(const VehicleState& m, Time now, const ValidationLimits& l) {
  return first({check_id(m.id, l), check_number(m.position_m, -l.max_abs_position_m, l.max_abs_position_m),
                check_number(m.speed_mps, 0.0, l.max_speed_mps),
                check_number(m.accel_mps2, -l.max_abs_accel_mps2, l.max_abs_accel_mps2),
                check_number(m.lateral_progress, 0.0, 1.0), check_lane(m.lane, l), check_lane(m.target_lane, l),
                check_stamp(m.stamp, now, l), check_stance(m, l)});
}

// An intent's `since` may lie long in the past (the signal stays on), never in the future.
Check check(const MergeIntent& m, Time now, const ValidationLimits& l) {
  return first({check_id(m.vehicle, l), check_lane(m.from_lane, l), check_lane(m.to_lane, l), check_epoch(m.since),
                m.since > now + l.max_future ? Check{Refusal::stamp_in_future} : Check{}, check_epoch(m.stamp)});
}

Check check(const MergeRequest& m, Time now, const ValidationLimits& l) {
  return first({check_version(m.version), check_id(m.from, l), check_id(m.to, l),
                m.from == m.to ? Check{Refusal::self_addressed} : Check{}, check_request_id(m.request_id),
                check_lane(m.target_lane, l), check_number(m.gap_m, -l.max_abs_gap_m, l.max_abs_gap_m),
                check_stamp(m.sent_at, now, l)});
}

Check check(const MergeResponse& m, Time now, const ValidationLimits& l) {
  const bool decision_known = m.decision == Decision::consent || m.decision == Decision::reject;
  const bool reason_known = static_cast<std::uint8_t>(m.reason) <= static_cast<std::uint8_t>(RejectReason::bad_request);
  return first({check_version(m.version), check_id(m.from, l), check_id(m.to, l),
                m.from == m.to ? Check{Refusal::self_addressed} : Check{}, check_request_id(m.request_id),
                decision_known && reason_known ? Check{} : Refusal::unknown_enum, check_stamp(m.sent_at, now, l)});
}

Check check(const MergeStatus& m, Time now, const ValidationLimits& l) {
  const bool phase_known = static_cast<std::uint8_t>(m.phase) <= static_cast<std::uint8_t>(last_merge_phase);
  const bool reason_known = static_cast<std::uint8_t>(m.reason) <= static_cast<std::uint8_t>(last_status_reason);
  return first({check_version(m.version), check_id(m.vehicle, l),
                phase_known && reason_known ? Check{} : Refusal::unknown_enum, check_stamp(m.stamp, now, l)});
}

Check check(const ClockTick& m, Time now, const ValidationLimits& l) {
  return m.time < Duration{} ? Check{Refusal::out_of_range} : check_stamp(m.time, now, l);
}

Check check(const StepReport& m, Time, const ValidationLimits& l) { return check_id(m.vehicle, l); }

}  // namespace

const char* to_string(Refusal r) noexcept {
  switch (r) {
    case Refusal::bad_id: return "bad_id";
    case Refusal::not_finite: return "not_finite";
    case Refusal::out_of_range: return "out_of_range";
    case Refusal::unknown_lane: return "unknown_lane";
    case Refusal::unknown_enum: return "unknown_enum";
    case Refusal::bad_version: return "bad_version";
    case Refusal::stamp_in_future: return "stamp_in_future";
    case Refusal::stamp_too_old: return "stamp_too_old";
    case Refusal::self_addressed: return "self_addressed";
    case Refusal::wrong_partition: return "wrong_partition";
    case Refusal::bad_stance: return "bad_stance";
  }
  return "unknown";
}

bool valid_vehicle_id(std::string_view id, std::size_t max_length) noexcept {
  if (id.empty() || id.size() > max_length) return false;
  for (char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::optional<Refusal> validate(const Message& message, Time now, const ValidationLimits& limits) noexcept {
  return std::visit([&](const auto& m) { return check(m, now, limits); }, message);
}

}  // namespace row
