#pragma once
/// @file
/// @brief Private: the one place where the project's values meet the Protobuf records of idl/row/trace.proto, and
/// the checks both the writer and the reader apply.

#include <cstdint>
#include <optional>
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
