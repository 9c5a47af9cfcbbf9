#pragma once
/// @file
/// @brief One description of each message's fields: the table every conversion is written from. Adding a field
/// to a message touches idl/row/messages.idl (and idl/row/trace.proto when traces carry it), the struct of
/// messages.hpp and its line here; the vendors' conversions, the trace codec, equality and the fuzz decoders
/// follow from the table.
///
/// For each message T, ROW_FIELDS_<T>(X) expands X(member, wire, trace) once per field, in the order of
/// idl/row/messages.idl:
///   member  the field of row::T (messages.hpp)
///   wire    the field of row::wire::T (idl/row/messages.idl), the same name in both vendors' generated types
///   trace   the field of row.trace.pb.T (idl/row/trace.proto); ClockTick and StepReport are not in traces
/// How a field is carried follows from the member's C++ type: std::string (a string, NUL-free on the wire), Time
/// (int64 nanoseconds, `_ns` on the wire), an enumeration (an octet on the wire; its raw number is kept, validation
/// judges the range), or a number of the same type on both sides.
///
/// for_each_field(m, f) calls f(wire_name, field) for every field of m in that order: the table as a C++ visitor.

// clang-format off
//       member             wire (idl)          trace (proto)
#define ROW_FIELDS_VehicleState(X) \
  X(id,                id,                 id) \
  X(seq,               seq,                seq) \
  X(stamp,             stamp_ns,           stamp_ns) \
  X(position_m,        position_m,         position_m) \
  X(lane,              lane,               lane) \
  X(target_lane,       target_lane,        target_lane) \
  X(speed_mps,         speed_mps,          speed_mps) \
  X(accel_mps2,        accel_mps2,         accel_mps2) \
  X(lateral_progress,  lateral_progress,   lateral_progress) \
  X(negotiates,        negotiates,         negotiates) \
  X(grant_to,          grant_to,           grant_to) \
  X(grant_request,     grant_request,      grant_request) \
  X(echo_to,           echo_to,            echo_to) \
  X(echo_request,      echo_request,       echo_request) \
  X(echo_answer,       echo_answer,        echo_answer) \
  X(echo_reason,       echo_reason,        echo_reason)

#define ROW_FIELDS_MergeIntent(X) \
  X(vehicle,           vehicle,            vehicle) \
  X(from_lane,         from_lane,          from_lane) \
  X(to_lane,           to_lane,            to_lane) \
  X(since,             since_ns,           since_ns) \
  X(active,            active,             active) \
  X(stamp,             stamp_ns,           stamp_ns)

#define ROW_FIELDS_MergeRequest(X) \
  X(version,           version,            version) \
  X(from,              from_id,            from) \
  X(request_id,        request_id,         request_id) \
  X(to,                to_id,              to) \
  X(target_lane,       target_lane,        target_lane) \
  X(sent_at,           sent_at_ns,         sent_at_ns) \
  X(gap_m,             gap_m,              gap_m)

#define ROW_FIELDS_MergeResponse(X) \
  X(version,           version,            version) \
  X(from,              from_id,            from) \
  X(request_id,        request_id,         request_id) \
  X(to,                to_id,              to) \
  X(decision,          decision,           decision) \
  X(reason,            reason,             reason) \
  X(sent_at,           sent_at_ns,         sent_at_ns)

#define ROW_FIELDS_MergeStatus(X) \
  X(version,           version,            version) \
  X(vehicle,           vehicle,            vehicle) \
  X(request_id,        request_id,         request_id) \
  X(phase,             phase,              phase) \
  X(reason,            reason,             reason) \
  X(stamp,             stamp_ns,           stamp_ns)

#define ROW_FIELDS_ClockTick(X) \
  X(step,              step,               step) \
  X(time,              time_ns,            time_ns) \
  X(expected_samples,  expected_samples,   expected_samples)

#define ROW_FIELDS_StepReport(X) \
  X(vehicle,           vehicle,            vehicle) \
  X(step,              step,               step) \
  X(samples_written,   samples_written,    samples_written)

/// Y(T) once per message type, in the order of Message's alternatives.
#define ROW_MESSAGES(Y) \
  Y(VehicleState) Y(MergeIntent) Y(MergeRequest) Y(MergeResponse) Y(MergeStatus) Y(ClockTick) Y(StepReport)

/// Y(T) once per message type that traces carry (idl/row/trace.proto).
#define ROW_TRACED_MESSAGES(Y) Y(VehicleState) Y(MergeIntent) Y(MergeRequest) Y(MergeResponse) Y(MergeStatus)
// clang-format on

#include <cstdint>
#include <type_traits>

#include "row/protocol/messages.hpp"

namespace row {

/// @return a field that is not a string as the number it travels as: a Time as int64 nanoseconds, an enumeration as
/// its raw octet (whether or not it names an enumerator), a number as it is.
template <typename T>
constexpr auto as_number(T v) noexcept {
  if constexpr (std::is_same_v<T, Time>) {
    return static_cast<std::int64_t>(v.count());
  } else if constexpr (std::is_enum_v<T>) {
    return static_cast<std::underlying_type_t<T>>(v);
  } else {
    static_assert(std::is_arithmetic_v<T>, "a field is a string, a Time, an enumeration or a number");
    return v;
  }
}

/// @return the field of type T that travels as the number `n` (as_number's inverse; an enumeration keeps any raw
/// number: validation judges the range).
template <typename T, typename N>
constexpr T from_number(N n) noexcept {
  if constexpr (std::is_same_v<T, Time>) {
    return Time{static_cast<std::int64_t>(n)};
  } else {
    return static_cast<T>(n);
  }
}

#define ROW_FIELD_VISIT(member, wire, trace) f(#wire, m.member);
#define ROW_DEFINE_FOR_EACH_FIELD(T)       \
  template <typename F>                    \
  void for_each_field(const T& m, F&& f) { \
    ROW_FIELDS_##T(ROW_FIELD_VISIT)        \
  }                                        \
  template <typename F>                    \
  void for_each_field(T& m, F&& f) {       \
    ROW_FIELDS_##T(ROW_FIELD_VISIT)        \
  }
ROW_MESSAGES(ROW_DEFINE_FOR_EACH_FIELD)
#undef ROW_DEFINE_FOR_EACH_FIELD
#undef ROW_FIELD_VISIT

}  // namespace row
