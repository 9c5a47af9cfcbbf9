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
/// CLOCK_MONOTONIC). Without partitions every state is delivered to every vehicle: the cost grows with N^2
/// (docs/performance.md).
///
/// The road: 3 lanes, vehicle i in lane i % 3 at 30 m * (i / 3) + 10 m * (i % 3) (a vehicle every 30 m in each lane,
/// one every 10 m of road: 20 per 200 m). With road-segment partitions (segment_length_m > 0, BackendConfig), each
/// vehicle reads only its own and the adjacent segments, and discovery is "every vehicle holds a state of every
/// vehicle within its own and the adjacent segments" (its neighbours, counted from the positions).

#include <atomic>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "bench/launcher.hpp"

namespace row::bench {

struct ScaleOptions {
  std::string vendor = "cyclonedds";
  int vehicles = 10;
  int domain = 172;
  double discovery_bound_s = 60.0;  ///< give up waiting for discovery after this
  double window_s = 10.0;           ///< the measurement window after discovery
  double segment_length_m = 0.0;    ///< road-segment partitions of vehicle_state; 0: off (every vehicle hears all)
};

/// Where vehicle `i` of the benchmark's road stands (see the file comment).
struct RoadPlace {
  double position_m = 0.0;
  int lane = 0;
};
/// @return the place of vehicle `i` (0-based) on the benchmark's road.
RoadPlace road_place(int i) noexcept;
/// @return for each of `vehicles` vehicles on that road, how many others it must hear: all others when
///         segment_length_m is 0, else those whose segment is within one of its own.
std::vector<int> expected_neighbours(int vehicles, double segment_length_m);

struct ScaleResult {
  int vehicles = 0;
  int heard_all = 0;              ///< processes that heard every neighbour
  double segment_length_m = 0.0;  ///< as run; 0: no partitions
  int segments = 1;               ///< road segments the fleet occupies (1 without partitions)
  double neighbours_mean = 0.0;   ///< neighbours each vehicle must hear (mean over the fleet)
  int neighbours_min = 0;
  int neighbours_max = 0;
  std::optional<double> discovery_s;  ///< nullopt when not every process heard every neighbour within the bound
  double rss_mb_max = 0.0;
  double rss_mb_median = 0.0;
  double pss_mb_median = 0.0;     ///< proportional set size: shared library pages divided among the N
  double cpu_percent_host = 0.0;  ///< the N processes' CPU in the window / (window * processors) * 100
  double state_age_p99_ms = 0.0;
  double state_age_max_ms = 0.0;
  std::uint64_t refused = 0;  ///< samples refused by validation, all processes (expected 0)
  /// Processes that wrote no report when stopped (not within the launcher's grace): their state ages and refusals
  /// are missing from the figures above; everything else was measured on all N.
  int reports_missing = 0;
};

/// @brief Runs the fleet of state publishers, measures, ends every process through `launcher`, removes its files.
/// @return the result, or why it could not be measured. Bounded by discovery_bound_s + window_s + the grace.
std::variant<ScaleResult, std::string> run_scale(const ScaleOptions& options, Launcher& launcher,
                                                 const std::atomic<bool>& stop);

}  // namespace row::bench
