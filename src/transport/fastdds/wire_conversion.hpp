#pragma once
/// @file
/// @brief Field-by-field conversion between the project's message values (row/protocol/messages.hpp) and the
/// types fastddsgen generates from idl/row/messages.idl (row::wire).
///
/// Faithful in both directions and without validation: enumerations travel as raw octets (an out-of-range octet
/// becomes an out-of-range enumerator, which the project's validation layer rejects later), times as signed
/// nanoseconds. Every function allocates only for the strings it copies and is thread-safe.

#include <cstddef>

#include "row/protocol/messages.hpp"
#include "row_fastdds_wire/messages.h"

namespace row::transport::fastdds {

/// The longest key string (vehicle id) the generated code can hash: fastddsgen 2.3.0 sizes the key buffer of an
/// unbounded string for 255 characters, and a longer key would overflow it.
inline constexpr std::size_t max_key_length = 255;

/// @return whether the key field of `m` (the vehicle or requester id; ClockTick has none) has at most
///         max_key_length characters. Does not allocate.
bool key_fits(const Message& m) noexcept;

/// @return the wire sample carrying `m`.
wire::VehicleState to_wire(const VehicleState& m);
/// @return the wire sample carrying `m`.
wire::MergeIntent to_wire(const MergeIntent& m);
/// @return the wire sample carrying `m`.
wire::MergeRequest to_wire(const MergeRequest& m);
/// @return the wire sample carrying `m`.
wire::MergeResponse to_wire(const MergeResponse& m);
/// @return the wire sample carrying `m`.
wire::MergeStatus to_wire(const MergeStatus& m);
/// @return the wire sample carrying `m`.
wire::ClockTick to_wire(const ClockTick& m);
/// @return the wire sample carrying `m`.
wire::StepReport to_wire(const StepReport& m);

/// @return the project's value of the received sample `w`.
VehicleState from_wire(const wire::VehicleState& w);
/// @return the project's value of the received sample `w`.
MergeIntent from_wire(const wire::MergeIntent& w);
/// @return the project's value of the received sample `w`.
MergeRequest from_wire(const wire::MergeRequest& w);
/// @return the project's value of the received sample `w`.
MergeResponse from_wire(const wire::MergeResponse& w);
/// @return the project's value of the received sample `w`.
MergeStatus from_wire(const wire::MergeStatus& w);
/// @return the project's value of the received sample `w`.
ClockTick from_wire(const wire::ClockTick& w);
/// @return the project's value of the received sample `w`.
StepReport from_wire(const wire::StepReport& w);

}  // namespace row::transport::fastdds
