#pragma once
/// @file
/// @brief Project durations (std::chrono) as Fast DDS durations.

#include <fastdds/rtps/common/Time_t.h>

#include <chrono>
#include <cstdint>

namespace row::transport::fastdds {

/// @return `d` as a Fast DDS duration (seconds and nanoseconds); a negative duration becomes zero.
///         Does not allocate.
inline eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds d) noexcept {
  if (d.count() <= 0) return eprosima::fastrtps::Duration_t{0, 0};
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(d);
  const auto rest = d - seconds;
  return eprosima::fastrtps::Duration_t{static_cast<std::int32_t>(seconds.count()),
                                        static_cast<std::uint32_t>(rest.count())};
}

}  // namespace row::transport::fastdds
