#pragma once
/// @file
/// @brief The project's own message values: what vehicles say to each other, independent of any DDS vendor.
///
/// Each struct mirrors one topic of idl/row/messages.idl field by field; row/protocol/message_fields.hpp lists the
/// fields once, and the adapters, the trace codec, equality and the fuzz decoders are written from that table. Units
/// are SI and in the field names. Positions are of the front bumper along the road, lanes are numbered from 0 (Fig 11:
/// L0..L3; the two-lane scenario of Fig 2 uses L1 as the original lane and L2 as the target).

#include <cstdint>
#include <string>
#include <variant>

#include "row/model/time.hpp"

namespace row {

/// Version of the negotiation protocol carried in every negotiation message (docs/protocol.md).
inline constexpr std::uint16_t protocol_version = 2;

using VehicleId = std::string;
using LaneIndex = std::int32_t;
/// Unique per requesting vehicle: the pair (requester id, request id) names one negotiation.
using RequestId = std::uint64_t;

/// Why a responder rejected. Sent on the wire as a number.
enum class RejectReason : std::uint8_t {
  none = 0,
  unsafe_gap = 1,   ///< The requester is inside the responder's forbidden area.
  policy = 2,       ///< The responder chose not to yield (for example a probabilistic responder).
  busy = 3,         ///< The area is already granted to another vehicle.
  bad_request = 4,  ///< A field of the request is invalid.
};

/// What a vehicle's state says of the newest answer it gave to one request (docs/protocol.md, 3.9). Sent on the
/// wire as a number.
enum class EchoAnswer : std::uint8_t {
  none = 0,     ///< the state echoes no request (echo_to empty)
  heard = 1,    ///< the request was heard and answered without words: by motion (a silent answer), or not yet
  consent = 2,  ///< answered with a consent
  reject = 3,   ///< answered with a reject; echo_reason says why
};
inline constexpr EchoAnswer last_echo_answer = EchoAnswer::reject;

/// Topic "row_vehicle_state": keyed by id, published at a fixed rate by every vehicle.
struct VehicleState {
  VehicleId id;
  std::uint64_t seq = 0;          ///< Increments by one per sample of this vehicle.
  Time stamp{};                   ///< When the state was measured (the sender's run time).
  double position_m = 0.0;        ///< Longitudinal position of the front bumper.
  LaneIndex lane = 0;             ///< The lane the vehicle is in (the origin lane during a lateral move).
  LaneIndex target_lane = 0;      ///< The lane it moves towards; equal to lane when not changing lanes.
  double speed_mps = 0.0;         ///< Longitudinal speed, >= 0.
  double accel_mps2 = 0.0;        ///< Longitudinal acceleration.
  double lateral_progress = 0.0;  ///< 0 in the centre of lane, 1 in the centre of target_lane (A4: both occupied).
  /// The vehicle's negotiation stance (version 2, docs/protocol.md 3.9). `negotiates` false: it echoes nothing and
  /// the paper's silence rule applies to it.
  bool negotiates = false;
  VehicleId grant_to;           ///< who holds its negotiable area; empty when nobody does
  RequestId grant_request = 0;  ///< the request it granted; 0 when nobody holds the area
  VehicleId echo_to;            ///< the requester whose request this sample echoes; empty when none
  RequestId echo_request = 0;   ///< that request's id
  EchoAnswer echo_answer = EchoAnswer::none;
  RejectReason echo_reason = RejectReason::none;  ///< with echo_answer reject: why
};

/// Topic "row_merge_intent": the turn signal. FCFS between merging vehicles compares `since`.
struct MergeIntent {
  VehicleId vehicle;
  LaneIndex from_lane = 0;
  LaneIndex to_lane = 0;
  Time since{};        ///< When the vehicle first showed this intent; unchanged while it stays on.
  bool active = true;  ///< false: the signal is off (merge completed or given up).
  Time stamp{};        ///< When this sample was written.
};

/// Topic "row_merge_request": V_ego asks V_f2 for its negotiable area.
struct MergeRequest {
  std::uint16_t version = protocol_version;
  RequestId request_id = 0;
  VehicleId from;  ///< The merging vehicle.
  VehicleId to;    ///< The addressed f2.
  LaneIndex target_lane = 0;
  Time sent_at{};
  double gap_m = 0.0;  ///< d(V_ego, V_f2) the requester saw when it asked (information for the responder).
};

enum class Decision : std::uint8_t { consent = 0, reject = 1 };

/// Topic "row_merge_response": V_f2's answer.
struct MergeResponse {
  std::uint16_t version = protocol_version;
  RequestId request_id = 0;
  VehicleId from;  ///< The responder (must be the request's `to`).
  VehicleId to;    ///< The requester.
  Decision decision = Decision::consent;
  RejectReason reason = RejectReason::none;
  Time sent_at{};
};

/// What a merging vehicle reports. `declined` ends a negotiation without a move: the vehicle stays in its lane and
/// goes on adjusting (the reason says why); `aborted` ends the lane change itself.
enum class MergePhase : std::uint8_t { started = 0, completed = 1, returned = 2, aborted = 3, declined = 4 };
inline constexpr MergePhase last_merge_phase = MergePhase::declined;

/// Why a merge phase was reported; see docs/protocol.md.
enum class StatusReason : std::uint8_t {
  none = 0,
  direct_gap = 1,        ///< started: Eq 2 held, no negotiation needed.
  consented = 2,         ///< started: f2 consented explicitly or implicitly.
  acquiesced = 3,        ///< started: the feedback window passed in silence with f2 alive and not accelerating.
  rss_gap = 4,           ///< started: the RSS rule held.
  f2_accelerated = 5,    ///< returned/aborted: Section 6.2.1.
  intrusion = 6,         ///< returned/aborted: another vehicle entered the area (Section 6.2.2).
  peer_lost = 7,         ///< aborted: f2's state stream stopped.
  space_ahead_lost = 8,  ///< returned/aborted: the space ahead no longer fits (type 6).
  gave_up = 9,           ///< aborted: the merging vehicle gave up (time budget, scenario end).
  lane_reached = 10,     ///< completed.
  rejected = 11,         ///< declined: f2 rejected, explicitly or by accelerating.
  yielded = 12,          ///< declined: another merging vehicle holds the right-of-way (FCFS, Section 6.1.3).
  contended = 13,        ///< declined: three or more vehicles want the area; given up for now (Section 6.1).
  gap_lost = 14,         ///< declined: the gap no longer met Eq 3 during the window (or f2 changed).
  unanswered = 15,       ///< declined: a negotiating f2's state never echoed the request within the window.
};
inline constexpr StatusReason last_status_reason = StatusReason::unanswered;

/// Topic "row_merge_status": what the merging vehicle did.
struct MergeStatus {
  std::uint16_t version = protocol_version;
  VehicleId vehicle;
  RequestId request_id = 0;  ///< 0 when the phase did not follow a negotiation.
  MergePhase phase = MergePhase::started;
  StatusReason reason = StatusReason::none;
  Time stamp{};
};

/// Topic "row_clock_tick": the lockstep clock master announces step `step` at run time `time`.
struct ClockTick {
  std::uint64_t step = 0;
  Time time{};
  /// Number of samples all vehicles together wrote during the previous step (so a vehicle knows when it has heard
  /// everything of step-1 before it advances).
  std::uint32_t expected_samples = 0;
};

/// Topic "row_step_report": a vehicle reports that it finished step `step` having written `samples_written` samples.
struct StepReport {
  VehicleId vehicle;
  std::uint64_t step = 0;
  std::uint32_t samples_written = 0;
};

bool operator==(const VehicleState& a, const VehicleState& b) noexcept;
bool operator==(const MergeIntent& a, const MergeIntent& b) noexcept;
bool operator==(const MergeRequest& a, const MergeRequest& b) noexcept;
bool operator==(const MergeResponse& a, const MergeResponse& b) noexcept;
bool operator==(const MergeStatus& a, const MergeStatus& b) noexcept;
bool operator==(const ClockTick& a, const ClockTick& b) noexcept;
bool operator==(const StepReport& a, const StepReport& b) noexcept;

/// Any message of the protocol.
using Message =
    std::variant<VehicleState, MergeIntent, MergeRequest, MergeResponse, MergeStatus, ClockTick, StepReport>;

/// The topics, in the order of Message's alternatives.
enum class Topic : std::uint8_t {
  vehicle_state = 0,
  merge_intent = 1,
  merge_request = 2,
  merge_response = 3,
  merge_status = 4,
  clock_tick = 5,
  step_report = 6,
};
inline constexpr std::size_t topic_count = 7;

/// @return the topic a message travels on.
inline Topic topic_of(const Message& m) noexcept { return static_cast<Topic>(m.index()); }
/// @return the vehicle that sent the message (empty for a ClockTick, which the clock master sends).
const VehicleId& sender_of(const Message& m) noexcept;

/// @return the DDS topic name, e.g. "row_vehicle_state".
const char* topic_name(Topic t) noexcept;
const char* to_string(Decision d) noexcept;
const char* to_string(RejectReason r) noexcept;
const char* to_string(EchoAnswer a) noexcept;
const char* to_string(MergePhase p) noexcept;
const char* to_string(StatusReason r) noexcept;

}  // namespace row
