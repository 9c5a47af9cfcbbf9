#pragma once
/// @file
/// @brief Simulation time: integer nanoseconds since the run's epoch.
///
/// The core never reads a clock. Every function that needs the time takes a `Time` argument, so a test can put a
/// timer exactly at its boundary (2.999 s against 3.000 s) and two runs with the same inputs give the same result.

#include <chrono>
#include <cmath>
#include <cstdint>

namespace row {

/// A point in time, in nanoseconds since the start of the run. Integer, so sums of steps are exact.
using Time = std::chrono::nanoseconds;
/// A length of time; the same representation as Time.
using Duration = std::chrono::nanoseconds;

/// @return t in seconds.
constexpr double to_seconds(Duration t) noexcept { return static_cast<double>(t.count()) * 1e-9; }

/// @return s seconds, rounded to the nearest nanosecond. s must be finite.
inline Duration from_seconds(double s) noexcept { return Duration{static_cast<std::int64_t>(std::llround(s * 1e9))}; }

}  // namespace row
