#pragma once
/// @file
/// @brief What a trace says, in numbers (`row trace summary`) and in blame (`row trace blame`). Pure functions of a
/// Trace: no I/O.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "row/trace/trace.hpp"

namespace row::trace {

/// One merging vehicle's lane change as its messages tell it.
struct MergeSummary {
  VehicleId vehicle;
  /// "completed" when a completed status was sent; otherwise the last status decides: "returned", "aborted", or
  /// "unfinished" (a lane change started and was still under way when the trace ended); "none" without status.
  std::string outcome = "none";
  std::optional<Time> started_at;    ///< first started status
  std::optional<Time> completed_at;  ///< the completed status: the lane change's time cost from the run's start
  std::optional<StatusReason> last_reason;
  std::uint32_t requests = 0;   ///< requests sent
  std::uint32_t consents = 0;   ///< explicit consents received
  std::uint32_t rejects = 0;    ///< explicit rejects received
  std::uint32_t timed_out = 0;  ///< requests no response answered (silence: the window decided)
  std::uint32_t returns = 0;    ///< returned statuses
};

struct TraceSummary {
  std::size_t steps = 0;  ///< distinct steps with entries
  std::int64_t first_step = 0;
  std::int64_t last_step = 0;
  Time last_stamp{};                       ///< the newest state stamp
  std::array<std::size_t, 5> per_topic{};  ///< entries per recorded topic, in Topic order
  /// Merging vehicles of the header in its order, then any other vehicle that sent a request or a status.
  std::vector<MergeSummary> merges;
};

/// @return the numbers of `trace`. Allocates.
TraceSummary summarize(const Trace& trace);

/// @return the text `row trace summary` prints: header, vehicles, steps, counts per topic, each merging vehicle's
/// lane change, the events and the digest. Deterministic.
std::string summary_text(const Trace& trace);

/// Who broke the right-of-way, from the referee's events.
struct Blame {
  std::vector<TraceEvent> incidents;  ///< events of kind "collision" or "violation", in time order (stable)
  /// For each collision among the incidents (same order): the first violation at or before it committed by one of
  /// the two vehicles, if any (as the referee judges: the nonowner of the area is responsible).
  std::vector<std::pair<TraceEvent, std::optional<TraceEvent>>> collisions;
};

/// @return the incidents of `trace` and, for each collision, the first violation behind it.
Blame blame(const Trace& trace);

/// @return the text `row trace blame` prints; "no collision" when the trace records none.
std::string blame_text(const Trace& trace);

/// @return "12.300" for 12.3 s (fixed, millisecond precision).
std::string seconds_text(Time t);

}  // namespace row::trace
