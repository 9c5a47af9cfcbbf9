#pragma once
/// @file
/// @brief What a trace says, in numbers (`row trace summary`) and in blame (`row trace blame`). Pure functions of a
/// Trace, and the same read from a file as a stream (`..._of_file`: memory bounded by the largest record and the
/// requests, not by the number of states).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "row/trace/trace.hpp"

namespace row::trace {

/// One merging vehicle's lane change as its states and messages tell it.
struct MergeSummary {
  VehicleId vehicle;
  /// "completed" when its states show it in its target lane (the header's) with its lateral move finished;
  /// otherwise the last status decides: "returned", "aborted", or "unfinished" (a lane change started and was still
  /// under way when the trace ended); "none" without status. A completed status is never taken on its word.
  std::string outcome = "none";
  std::optional<Time> started_at;    ///< first started status
  std::optional<Time> completed_at;  ///< the stamp of its first state in its target lane: the lane change's time cost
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
  /// Completed statuses the states contradict: no state of the vehicle (a merging vehicle of the header) in its
  /// target lane before or with it, or a vehicle the header does not list as merging. Not taken.
  std::vector<MergeStatus> contradicted;
};

/// @return the numbers of `trace`. Allocates.
TraceSummary summarize(const Trace& trace);

/// @return the text `row trace summary` prints: header, vehicles, steps, counts per topic, each merging vehicle's
/// lane change, the events and the digest. Deterministic.
std::string summary_text(const Trace& trace);

/// @return summary_text of the trace file at `path`, read record by record (stream_trace_file), or the first problem.
std::variant<std::string, TraceError> summary_text_of_file(const std::string& path);

/// summary_text_of_file for a trace that may be incomplete: `text` is the summary of what the file holds, also when
/// the only problem is its missing end record (`error` then says so, with TraceError::incomplete); otherwise `text`
/// is empty whenever `error` is set.
struct FileSummary {
  std::string text;
  std::optional<TraceError> error;
};
FileSummary summarize_file(const std::string& path);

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

/// @return blame_text of the trace file at `path`, read as a stream (its entries are checked, not kept), or the
/// first problem.
std::variant<std::string, TraceError> blame_text_of_file(const std::string& path);

/// @return "12.300" for 12.3 s (fixed, millisecond precision).
std::string seconds_text(Time t);

}  // namespace row::trace
