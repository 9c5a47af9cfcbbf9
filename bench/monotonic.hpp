#pragma once
/// @file
/// @brief The one clock of the benchmarks: CLOCK_MONOTONIC, shared by every process of one host.

#include <time.h>

#include "row/model/time.hpp"

namespace row::bench {

/// @return CLOCK_MONOTONIC now, as the project's Time (ns). Every process of the host reads the same clock, so a
///         stamp written in one process is comparable with this in another.
inline Time monotonic_now() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return Time{static_cast<Time::rep>(ts.tv_sec) * 1000000000 + ts.tv_nsec};
}

}  // namespace row::bench
