#include "row/protocol/messages.hpp"

#include "row/protocol/message_fields.hpp"

namespace row {

// Equal when every field of the table (message_fields.hpp) is equal.
#define ROW_FIELD_EQUAL(member, wire, trace) &&a.member == b.member
#define ROW_DEFINE_EQUAL(T) \
  bool operator==(const T& a, const T& b) noexcept { return true ROW_FIELDS_##T(ROW_FIELD_EQUAL); }
ROW_MESSAGES(ROW_DEFINE_EQUAL)
#undef ROW_DEFINE_EQUAL
#undef ROW_FIELD_EQUAL

const VehicleId& sender_of(const Message& m) noexcept {
  static const VehicleId clock_master;  // ClockTick has no vehicle sender
  switch (topic_of(m)) {
    case Topic::vehicle_state: return std::get<VehicleState>(m).id;
    case Topic::merge_intent: return std::get<MergeIntent>(m).vehicle;
    case Topic::merge_request: return std::get<MergeRequest>(m).from;
    case Topic::merge_response: return std::get<MergeResponse>(m).from;
    case Topic::merge_status: return std::get<MergeStatus>(m).vehicle;
    case Topic::clock_tick: return clock_master;
    case Topic::step_report: return std::get<StepReport>(m).vehicle;
  }
  return clock_master;
}

const char* topic_name(Topic t) noexcept {
  switch (t) {
    case Topic::vehicle_state: return "row_vehicle_state";
    case Topic::merge_intent: return "row_merge_intent";
    case Topic::merge_request: return "row_merge_request";
    case Topic::merge_response: return "row_merge_response";
    case Topic::merge_status: return "row_merge_status";
    case Topic::clock_tick: return "row_clock_tick";
    case Topic::step_report: return "row_step_report";
  }
  return "row_unknown";
}

const char* to_string(Decision d) noexcept {
  switch (d) {
    case Decision::consent: return "consent";
    case Decision::reject: return "reject";
  }
  return "unknown";
}

const char* to_string(RejectReason r) noexcept {
  switch (r) {
    case RejectReason::none: return "none";
    case RejectReason::unsafe_gap: return "unsafe_gap";
    case RejectReason::policy: return "policy";
    case RejectReason::busy: return "busy";
    case RejectReason::bad_request: return "bad_request";
  }
  return "unknown";
}

const char* to_string(EchoAnswer a) noexcept {
  switch (a) {
    case EchoAnswer::none: return "none";
    case EchoAnswer::heard: return "heard";
    case EchoAnswer::consent: return "consent";
    case EchoAnswer::reject: return "reject";
  }
  return "unknown";
}

const char* to_string(MergePhase p) noexcept {
  switch (p) {
    case MergePhase::started: return "started";
    case MergePhase::completed: return "completed";
    case MergePhase::returned: return "returned";
    case MergePhase::aborted: return "aborted";
    case MergePhase::declined: return "declined";
  }
  return "unknown";
}

const char* to_string(StatusReason r) noexcept {
  switch (r) {
    case StatusReason::none: return "none";
    case StatusReason::direct_gap: return "direct_gap";
    case StatusReason::consented: return "consented";
    case StatusReason::acquiesced: return "acquiesced";
    case StatusReason::rss_gap: return "rss_gap";
    case StatusReason::f2_accelerated: return "f2_accelerated";
    case StatusReason::intrusion: return "intrusion";
    case StatusReason::peer_lost: return "peer_lost";
    case StatusReason::space_ahead_lost: return "space_ahead_lost";
    case StatusReason::gave_up: return "gave_up";
    case StatusReason::lane_reached: return "lane_reached";
    case StatusReason::rejected: return "rejected";
    case StatusReason::yielded: return "yielded";
    case StatusReason::contended: return "contended";
    case StatusReason::gap_lost: return "gap_lost";
    case StatusReason::unanswered: return "unanswered";
  }
  return "unknown";
}

}  // namespace row
