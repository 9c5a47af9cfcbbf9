#pragma once
/// @file
/// @brief `row bench scale`: N vehicle processes at 20 Hz on this host, every one reading every other's state.
///
/// Each process is a `row bench peer --role=state` (a Transport like `row vehicle`'s, every topic subscribed). The
/// run: start all N at once (instant 0), wait until every one has heard all N-1 others (each writes a marker the
/// moment it has: discovery_s is the latest marker's instant), then measure for `window_s`: the CPU time all N used
/// in the window as a share of the host's processors, and each one's resident memory at the end of it. Then end
/// them (SIGTERM: each writes its report) and merge their state ages: at each of its 20 Hz steps after it heard
/// everybody, each vehicle notes the age of the newest state it holds from each neighbour (stamp to now, on
/// CLOCK_MONOTONIC). Every state is delivered to every vehicle: the cost grows with N^2 (docs/performance.md).

#include <atomic>
#include <optional>
#include <string>
#include <variant>

#include "bench/launcher.hpp"

namespace row::bench {

struct ScaleOptions {
  std::string vendor = "cyclonedds";
  int vehicles = 10;
  int domain = 172;
  double discovery_bound_s = 60.0;  ///< give up waiting for discovery after this
  double window_s = 10.0;           ///< the measurement window after discovery
};

struct ScaleResult {
  int vehicles = 0;
  int heard_all = 0;                   ///< processes that heard every neighbour
  std::optional<double> discovery_s;   ///< nullopt when not every process heard every neighbour within the bound
  double rss_mb_max = 0.0;
  double rss_mb_median = 0.0;
  double pss_mb_median = 0.0;          ///< proportional set size: shared library pages divided among the N
  double cpu_percent_host = 0.0;       ///< the N processes' CPU in the window / (window * processors) * 100
  double state_age_p99_ms = 0.0;
  double state_age_max_ms = 0.0;
  std::uint64_t refused = 0;           ///< samples refused by validation, all processes (expected 0)
};

/// @brief Runs the fleet of state publishers, measures, ends every process through `launcher`, removes its files.
/// @return the result, or why it could not be measured. Bounded by discovery_bound_s + window_s + the grace.
std::variant<ScaleResult, std::string> run_scale(const ScaleOptions& options, Launcher& launcher,
                                                 const std::atomic<bool>& stop);

}  // namespace row::bench
