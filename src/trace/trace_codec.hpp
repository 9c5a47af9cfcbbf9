#pragma once
/// @file
/// @brief Private: the one place where the project's values meet the Protobuf records of idl/row/trace.proto, and
/// the checks both the writer and the reader apply.

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "row/trace.pb.h"
#include "row/trace/trace.hpp"

namespace row::trace::codec {

/// The largest lane index a trace holds (lanes 0..max_lane).
inline constexpr LaneIndex max_lane = 15;

/// @return std::nullopt when `header` may be written and read, otherwise the first problem.
std::optional<std::string> check(const TraceHeader& header);
/// @return std::nullopt when the entry may be written and read, otherwise the first problem.
std::optional<std::string> check(std::int64_t step, const Message& message);
/// @return std::nullopt when the event may be written and read, otherwise the first problem.
std::optional<std::string> check(const TraceEvent& event);

/// @brief The checks that span records, which the writer and the reader both apply after the per-value checks:
/// every vehicle an entry or an event names is a vehicle of the header, and the steps of the entries never go
/// back (equal steps follow each other: all the messages of one step).
class RunCheck {
 public:
  /// Starts a run with the vehicles of a checked header.
  explicit RunCheck(const TraceHeader& header);
  /// @return std::nullopt and takes the entry's step as the newest, or the first problem (the step stays).
  std::optional<std::string> admit(const TraceEntry& entry);
  /// @return std::nullopt when the event names only vehicles of the header (or none), otherwise the problem.
  std::optional<std::string> check(const TraceEvent& event) const;
  /// @return true once an entry was admitted.
  bool any_entry() const noexcept { return any_entry_; }
  /// @return the step of the newest admitted entry.
  std::int64_t last_step() const noexcept { return last_step_; }

 private:
  std::optional<std::string> unknown(const char* what, const VehicleId& id) const;
  std::set<VehicleId> vehicles_;
  std::int64_t last_step_ = -1;
  bool any_entry_ = false;
};

/// The record for a checked header.
pb::TraceRecord header_record(const TraceHeader& header);
/// The record for a checked entry; `message` must be of a recorded topic.
pb::TraceRecord entry_record(std::int64_t step, const Message& message);
/// The footer record for checked events.
pb::TraceRecord footer_record(const std::vector<TraceEvent>& events);

/// @return the header of a record, checked, or what is wrong with it.
std::variant<TraceHeader, std::string> from_proto(const pb::TraceHeader& header);
/// @return the entry of a record, checked, or what is wrong with it.
std::variant<TraceEntry, std::string> from_proto(const pb::TraceEntry& entry);
/// @return the events of a footer, checked, or what is wrong with them.
std::variant<std::vector<TraceEvent>, std::string> from_proto(const pb::TraceFooter& footer);

/// @return the record as it is stored in a file: a varint byte count and the record's deterministic serialization.
std::string delimited(const pb::TraceRecord& record);

}  // namespace row::trace::codec
