// TraceWriter and serialize_trace: checked values into length-delimited records.
#include <cerrno>
#include <cstring>

#include "row/trace/trace.hpp"
#include "trace_codec.hpp"

namespace row::trace {

TraceVehicle to_trace_vehicle(const VehicleSetup& s) {
  TraceVehicle v;
  v.id = s.id;
  v.role = to_string(s.role);
  v.lane = s.lane;
  v.target_lane = s.role == Role::merging ? s.target_lane : s.lane;
  if (s.role == Role::merging) {
    v.strategy = to_string(s.strategy);
  } else {
    v.responder = to_string(s.responder);
  }
  return v;
}

std::string to_string(const TraceError& e) { return "byte " + std::to_string(e.offset) + ": " + e.message; }

TraceWriter::TraceWriter(std::string path, std::unique_ptr<std::ofstream> out)
    : path_(std::move(path)), out_(std::move(out)) {}
TraceWriter::TraceWriter(TraceWriter&&) noexcept = default;
TraceWriter& TraceWriter::operator=(TraceWriter&&) noexcept = default;

std::variant<TraceWriter, std::string> TraceWriter::open(const std::string& path) {
  auto out = std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc);
  if (!*out) return "cannot create " + path + ": " + std::strerror(errno);
  return TraceWriter(path, std::move(out));
}

TraceWriter::~TraceWriter() { close(); }

std::optional<std::string> TraceWriter::put(const std::string& record) {
  if (!out_) return std::string("the writer was moved from");
  pending_ += record;
  return std::nullopt;
}

std::optional<std::string> TraceWriter::flush() {
  if (!out_) return std::string("the writer was moved from");
  if (phase_ == Phase::closed) return std::nullopt;
  // One write of whole records (the stream's buffer is empty after each flush, so nothing is cut mid-record).
  out_->write(pending_.data(), static_cast<std::streamsize>(pending_.size()));
  pending_.clear();
  out_->flush();
  if (!*out_) return "cannot write " + path_ + ": " + std::strerror(errno);
  return std::nullopt;
}

std::optional<std::string> TraceWriter::write_header(const TraceHeader& header) {
  if (phase_ != Phase::header) return std::string("the header is written already");
  if (auto problem = codec::check(header)) return "header: " + *problem;
  if (auto error = put(codec::delimited(codec::header_record(header)))) return error;
  run_ = std::make_unique<codec::RunCheck>(header);
  phase_ = Phase::entries;
  return flush();
}

std::optional<std::string> TraceWriter::write(std::int64_t step, const Message& message) {
  if (!is_recorded(topic_of(message))) return std::nullopt;
  if (phase_ == Phase::header) return std::string("an entry before the header");
  if (phase_ != Phase::entries) return std::string("an entry after the footer");
  if (auto problem = codec::check(step, message)) return "entry " + std::to_string(entries_) + ": " + *problem;
  if (auto problem = run_->admit({step, message})) return "entry " + std::to_string(entries_) + ": " + *problem;
  if (auto error = put(codec::delimited(codec::entry_record(step, message)))) return error;
  ++entries_;
  return std::nullopt;
}

std::optional<std::string> TraceWriter::write_events(const std::vector<TraceEvent>& events) {
  if (phase_ == Phase::header) return std::string("a footer before the header");
  if (phase_ != Phase::entries) return std::string("the footer is written already");
  for (std::size_t i = 0; i < events.size(); ++i) {
    auto problem = codec::check(events[i]);
    if (!problem) problem = run_->check(events[i]);
    if (problem) return "event " + std::to_string(i) + ": " + *problem;
  }
  if (auto error = put(codec::delimited(codec::footer_record(events)))) return error;
  phase_ = Phase::footer_written;
  return flush();
}

std::optional<std::string> TraceWriter::close() {
  if (phase_ == Phase::closed || !out_) return std::nullopt;
  auto flushed = flush();
  phase_ = Phase::closed;
  out_->close();
  if (flushed) return flushed;
  if (!*out_) return "cannot finish " + path_ + ": " + std::strerror(errno);
  return std::nullopt;
}

std::variant<std::string, TraceError> serialize_trace(const Trace& trace) {
  std::string out;
  if (auto problem = codec::check(trace.header)) return TraceError{0, "header: " + *problem};
  out += codec::delimited(codec::header_record(trace.header));
  codec::RunCheck run(trace.header);
  for (std::size_t i = 0; i < trace.entries.size(); ++i) {
    const auto& [step, message] = trace.entries[i];
    if (!is_recorded(topic_of(message))) continue;
    auto problem = codec::check(step, message);
    if (!problem) problem = run.admit(trace.entries[i]);
    if (problem) return TraceError{out.size(), "entry " + std::to_string(i) + ": " + *problem};
    out += codec::delimited(codec::entry_record(step, message));
  }
  for (std::size_t i = 0; i < trace.events.size(); ++i) {
    auto problem = codec::check(trace.events[i]);
    if (!problem) problem = run.check(trace.events[i]);
    if (problem) return TraceError{out.size(), "event " + std::to_string(i) + ": " + *problem};
  }
  out += codec::delimited(codec::footer_record(trace.events));
  return out;
}

}  // namespace row::trace
