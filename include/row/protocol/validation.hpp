#pragma once
/// @file
/// @brief Validation at the seam: every incoming sample is checked here before the core sees it.
///
/// A bad sample is refused with a named reason and counted by the Transport; it never reaches the core. The checks
/// are pure functions of the message, the receiver's time and the limits, so they can be fuzzed and unit-tested.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "row/protocol/messages.hpp"

namespace row {

enum class Refusal : std::uint8_t {
  bad_id = 0,       ///< A vehicle id is empty, too long, or has a character outside [A-Za-z0-9_-].
  not_finite,       ///< A number is NaN or infinite.
  out_of_range,     ///< A number is outside its physical range (speed, acceleration, position, progress).
  unknown_lane,     ///< A lane index is outside [0, lane_count).
  unknown_enum,     ///< An enumeration octet has no meaning (decision, reason, phase).
  bad_version,      ///< A negotiation message of another protocol version.
  stamp_in_future,  ///< A time stamp further ahead of the receiver's time than max_future.
  stamp_too_old,    ///< A time stamp further behind the receiver's time than max_age.
  self_addressed,   ///< A request or response whose sender and addressee are the same vehicle.
  wrong_partition,  ///< A sample whose sender is not the DDS partition it was published in (BackendConfig::partition).
  bad_stance,       ///< A state whose negotiation stance contradicts itself (docs/protocol.md 1.5, rule 8).
};
inline constexpr std::size_t refusal_count = 11;

/// @return a short name, e.g. "out_of_range".
const char* to_string(Refusal r) noexcept;

/// The ranges a sample must lie in. Defaults are physical bounds for road vehicles, wider than any scenario's.
struct ValidationLimits {
  LaneIndex lane_count = 4;           ///< Lanes L0 .. L(lane_count-1); Fig 11 has four.
  double max_speed_mps = 60.0;        ///< Twice the paper's v_max.
  double max_abs_accel_mps2 = 20.0;   ///< Beyond any tyre's grip.
  double max_abs_position_m = 1.0e7;  ///< 10,000 km of road.
  double max_abs_gap_m = 1.0e7;
  Duration max_future = std::chrono::seconds{2};  ///< Clock skew tolerated between hosts.
  Duration max_age = std::chrono::seconds{60};
  std::size_t max_id_length = 31;
};

/// @return true when id has 1..max_length characters, all of [A-Za-z0-9_-]. Pure, no allocation.
bool valid_vehicle_id(std::string_view id, std::size_t max_length = 31) noexcept;

/// @brief Checks one incoming message.
/// @param now the receiver's current time (same epoch as the sender's stamps).
/// @return std::nullopt when the message may reach the core, otherwise the first reason to refuse it.
/// Pure: no allocation, thread-safe.
std::optional<Refusal> validate(const Message& message, Time now, const ValidationLimits& limits) noexcept;

}  // namespace row
