#pragma once
/// @file
/// @brief Traces: a file of what the vehicles of one run said, step by step, for summaries, plots and replay checks.
///
/// The format (idl/row/trace.proto, docs/trace.md) is a sequence of length-delimited Protobuf records: one header,
/// one entry per recorded message, exactly one footer (the last record) with the events the fleet noticed. No Protobuf
/// type appears in this header: a trace is read into and written from the project's own values.
///
/// @code
///   auto opened = row::trace::TraceWriter::open("run.trace");
///   if (auto* error = std::get_if<std::string>(&opened)) { /* report *error */ }
///   auto& writer = std::get<row::trace::TraceWriter>(opened);
///   writer.write_header(header);
///   writer.write(step, message);          // ClockTick and StepReport are skipped
///   writer.write_events(events);
///   writer.close();
///
///   auto read = row::trace::read_trace("run.trace");
///   if (auto* trace = std::get_if<row::trace::Trace>(&read)) std::cout << digest_hex(trace_digest(*trace));
/// @endcode

#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "row/model/params.hpp"
#include "row/protocol/messages.hpp"
#include "row/vehicle/vehicle.hpp"

namespace row::trace {

/// The schema version this library writes and the only one it reads.
inline constexpr std::uint32_t schema_version = 1;
/// The largest record a reader accepts (its length prefix), in bytes.
inline constexpr std::size_t max_record_bytes = std::size_t{1} << 20;

/// One vehicle of the run as the scenario placed it.
struct TraceVehicle {
  VehicleId id;
  std::string role = "driving";  ///< "merging" or "driving"
  LaneIndex lane = 0;
  LaneIndex target_lane = 0;  ///< merging: the lane it changes to; driving: its lane
  std::string strategy;       ///< "new" or "rss" for a merging vehicle, empty otherwise
  std::string responder;      ///< "rational", "probabilistic" or "human" for a driving vehicle, empty otherwise
};

/// The first record: what was run.
struct TraceHeader {
  std::uint32_t schema_version = trace::schema_version;
  std::string scenario;
  std::uint64_t seed = 0;
  std::string vendor;
  Duration step = std::chrono::milliseconds{100};  ///< lockstep period, > 0
  Duration until{};                                ///< planned run length
  std::vector<TraceVehicle> vehicles;
  Params params;  ///< the run's parameters (valid under row::validate)
};

/// Something the fleet noticed: kind "collision" (vehicle = rear, other = front), "violation" (vehicle broke the
/// right-of-way of other; detail starts with the violation's name), "vehicle_lost", ...
struct TraceEvent {
  Time time{};
  std::string kind;
  VehicleId vehicle;
  VehicleId other;
  std::string detail;
};

/// One recorded message and the lockstep step it was written in (-1: the initial states).
using TraceEntry = std::pair<std::int64_t, Message>;

/// A whole trace, as read.
struct Trace {
  TraceHeader header;
  std::vector<TraceEntry> entries;  ///< in file order
  std::vector<TraceEvent> events;   ///< from the footer; empty when it holds none
};

/// Why bytes are not a trace: the byte offset of the record (or varint) at fault, and what is wrong.
struct TraceError {
  std::size_t offset = 0;
  std::string message;
  /// The only problem is the missing end record: every record before it read and checked (a fleet killed mid-run
  /// leaves such a file). Readers that summarise may report what it holds, and must say that it is incomplete.
  bool incomplete = false;
};
/// @return "byte OFFSET: MESSAGE".
std::string to_string(const TraceError& e);

/// @return true for the topics a trace records: states, intents, requests, responses, statuses.
constexpr bool is_recorded(Topic t) noexcept { return t <= Topic::merge_status; }

/// @return the trace's description of a vehicle set up as `setup`.
TraceVehicle to_trace_vehicle(const VehicleSetup& setup);

namespace codec {
class RunCheck;
}

/// @brief Writes a trace file record by record: header, entries, footer, in that order.
///
/// Each write checks its value as the reader will (ids, enumerations, numbers finite and in range, vehicles of the
/// header, steps that never go back) and refuses what the reader would refuse, so a file this writer finished
/// (footer written) always reads back. A file without its footer is refused by the reader as incomplete. Not
/// thread-safe; movable, not copyable.
class TraceWriter {
 public:
  TraceWriter(TraceWriter&&) noexcept;
  TraceWriter& operator=(TraceWriter&&) noexcept;
  /// Writes what is held and closes the file, as close() (errors cannot be reported here).
  ~TraceWriter();

  /// @brief Creates (or truncates) the file at `path`.
  /// @return the writer, or a message naming the path and the system's reason.
  static std::variant<TraceWriter, std::string> open(const std::string& path);

  /// @return std::nullopt when written, otherwise why not (second header, invalid value, I/O error).
  std::optional<std::string> write_header(const TraceHeader& header);
  /// @brief Records `message` as written in `step` (>= -1). ClockTick and StepReport are skipped (std::nullopt).
  /// The record is held in memory until the next flush(), write_events() or close().
  /// @return std::nullopt when written or skipped, otherwise why not (no header yet, footer written, invalid value).
  std::optional<std::string> write(std::int64_t step, const Message& message);
  /// @brief Writes the records held since the last flush to the file in one write and flushes it. A writer that
  /// flushes after each step (row fleet does) leaves a file of whole records, readable up to the last flushed step,
  /// however its process ends (SIGKILL included); the header is flushed when it is written.
  /// @return std::nullopt when every byte reached the file, otherwise the I/O error.
  std::optional<std::string> flush();
  /// @brief Writes the footer; no entry may follow it.
  /// @return std::nullopt when written, otherwise why not.
  std::optional<std::string> write_events(const std::vector<TraceEvent>& events);
  /// @brief Flushes and closes the file (also done by the destructor, which cannot report errors).
  /// @return std::nullopt when every byte reached the file, otherwise the I/O error.
  std::optional<std::string> close();

  /// @return the number of entries written so far.
  std::size_t entries_written() const noexcept { return entries_; }

 private:
  enum class Phase : std::uint8_t { header, entries, footer_written, closed };
  TraceWriter(std::string path, std::unique_ptr<std::ofstream> out);
  std::optional<std::string> put(const std::string& record);

  std::string path_;
  std::unique_ptr<std::ofstream> out_;
  std::unique_ptr<codec::RunCheck> run_;  ///< from the header on
  std::string pending_;                   ///< records written since the last flush
  Phase phase_ = Phase::header;
  std::size_t entries_ = 0;
};

/// @brief The bytes of a trace file holding `trace` (header, entries and the footer, with or without events),
/// exactly as TraceWriter would write them.
/// @return the bytes, or the first invalid value with the offset its record would have had. Allocates.
std::variant<std::string, TraceError> serialize_trace(const Trace& trace);

/// @brief What a reader hands on, record by record, as it decodes a trace (stream_trace): the header first, then
/// each entry, then the footer's events. Every value has passed the reader's checks when it arrives; after an
/// error nothing more arrives.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void on_header(const TraceHeader& header) = 0;
  virtual void on_entry(const TraceEntry& entry) = 0;
  virtual void on_events(const std::vector<TraceEvent>& events) = 0;
};

/// @brief Decodes the bytes of a trace file record by record into `sink`. Never crashes, loops or allocates without
/// bound on any input: records are at most max_record_bytes, the header must come first with schema_version 1,
/// enumerations and lanes must be in range, numbers finite and within the seam's physical bounds, ids of
/// [A-Za-z0-9_-] and vehicles of the header, steps never going back, and the footer (the end record) must end the
/// file: a trace cut at a record boundary is refused as incomplete (docs/trace.md).
/// @return std::nullopt when the whole trace was read, otherwise the first problem with its byte offset.
std::optional<TraceError> stream_trace(std::string_view bytes, TraceSink& sink);

/// @brief stream_trace over the file at `path`, read in blocks: memory stays bounded by the largest record, whatever
/// the file's size. The file must be a regular file (row::io::open_input): a FIFO, a device or a directory is a
/// TraceError at offset 0, and so is a missing file.
/// @return std::nullopt when the whole trace was read, otherwise the first problem.
std::optional<TraceError> stream_trace_file(const std::string& path, TraceSink& sink);

/// @brief Reads a whole trace from the bytes of a file (stream_trace into a Trace).
/// @return the trace, or the first problem with its byte offset.
std::variant<Trace, TraceError> parse_trace(std::string_view bytes);

/// @brief Reads the whole file at `path` into a Trace (stream_trace_file). Its memory grows with the trace: the
/// commands that need only numbers stream instead (summary_text_of_file, fingerprint_of_file).
/// @return the trace, or the first problem; a missing or unreadable file is a TraceError at offset 0.
std::variant<Trace, TraceError> read_trace(const std::string& path);

/// @brief The digest of trace_digest, one entry at a time.
class TraceDigester {
 public:
  void add(const TraceEntry& entry);
  std::uint64_t value() const noexcept { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;  // FNV-1a 64 offset basis
};

/// @brief FNV-1a 64 over the deterministic serialization of the entries (steps and messages) only: the same run
/// gives the same digest whatever the header (vendor, seed, name) and the events say.
/// @return the digest. Pure, allocates transiently.
std::uint64_t trace_digest(const Trace& trace);

/// The entry count and digest of a trace file, as a stream.
struct TraceFingerprint {
  std::size_t entries = 0;
  std::uint64_t digest = 0;
};
/// @return the entry count and trace_digest of the file at `path`, read as a stream (bounded memory), or the first
/// problem.
std::variant<TraceFingerprint, TraceError> fingerprint_of_file(const std::string& path);

/// @return `digest` as 16 lower-case hex digits.
std::string digest_hex(std::uint64_t digest);

}  // namespace row::trace
