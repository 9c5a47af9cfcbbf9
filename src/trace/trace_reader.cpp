// stream_trace, parse_trace and read_trace: bytes (in memory or from a file, block by block) into checked values,
// one record at a time, or the first problem with its offset.
#include <cerrno>
#include <cstring>
#include <vector>

#include "row/io/input_file.hpp"
#include "row/trace/trace.hpp"
#include "trace_codec.hpp"

namespace row::trace {
namespace {

/// The bytes of a trace in memory.
class ByteSource {
 public:
  explicit ByteSource(std::string_view bytes) : bytes_(bytes) {}
  std::size_t offset() const noexcept { return pos_; }
  bool at_end() noexcept { return pos_ >= bytes_.size(); }
  bool failed() const noexcept { return false; }
  std::string failure() const { return {}; }
  /// @return the next byte, or -1 at the end.
  int next_byte() noexcept { return pos_ < bytes_.size() ? static_cast<unsigned char>(bytes_[pos_++]) : -1; }
  /// @return up to `n` next bytes (fewer at the end).
  std::string_view take(std::size_t n) noexcept {
    const auto got = bytes_.substr(pos_, n);
    pos_ += got.size();
    return got;
  }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

/// The bytes of a trace file, read in blocks: at most one block and one record in memory.
class FileSource {
 public:
  explicit FileSource(io::InputFile file) : file_(std::move(file)), block_(block_bytes) {}
  std::size_t offset() const noexcept { return offset_; }
  bool at_end() { return !fill(); }
  bool failed() const noexcept { return error_ != 0; }
  std::string failure() const { return std::string("cannot read: ") + std::strerror(error_); }
  int next_byte() {
    if (!fill()) return -1;
    ++offset_;
    return static_cast<unsigned char>(block_[begin_++]);
  }
  std::string_view take(std::size_t n) {
    record_.clear();
    while (record_.size() < n && fill()) {
      const std::size_t k = std::min(n - record_.size(), end_ - begin_);
      record_.append(block_.data() + begin_, k);
      begin_ += k;
      offset_ += k;
    }
    return record_;
  }

 private:
  static constexpr std::size_t block_bytes = 64 * 1024;
  /// @return true when a byte is buffered (reads the next block when none is).
  bool fill() {
    if (begin_ < end_) return true;
    if (error_ != 0 || eof_) return false;
    const long got = file_.read(block_.data(), block_.size());
    if (got < 0) {
      error_ = errno;
      return false;
    }
    if (got == 0) eof_ = true;
    begin_ = 0;
    end_ = static_cast<std::size_t>(got);
    return end_ > 0;
  }

  io::InputFile file_;
  std::vector<char> block_;
  std::string record_;
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  std::size_t offset_ = 0;
  int error_ = 0;
  bool eof_ = false;
};

/// A varint-32 length prefix: its value, or std::nullopt when it is cut off or longer than 5 bytes (or wider than
/// 32 bits).
template <typename Source>
std::optional<std::uint64_t> read_prefix(Source& source) {
  std::uint64_t value = 0;
  for (unsigned shift = 0; shift < 35; shift += 7) {
    const int byte = source.next_byte();
    if (byte < 0) return std::nullopt;
    value |= static_cast<std::uint64_t>(byte & 0x7F) << shift;
    if ((byte & 0x80) == 0) {
      if (value > 0xFFFFFFFFu) return std::nullopt;
      return value;
    }
  }
  return std::nullopt;
}

// What the next record may be.
enum class Expect : std::uint8_t { header, entry_or_footer, end };

/// One record's bytes into the sink, with the checks that span records.
class Decoder {
 public:
  explicit Decoder(TraceSink& sink) : sink_(sink) {}

  bool ended() const noexcept { return expect_ == Expect::end; }

  /// @return std::nullopt when the record `body` (record `index_`, at byte `at`) was handed on, else the problem.
  std::optional<TraceError> record(std::string_view body, std::size_t at, const std::string& where) {
    record_.Clear();
    if (!record_.ParseFromArray(body.data(), static_cast<int>(body.size()))) {
      return TraceError{at, where + "not a TraceRecord"};
    }
    switch (record_.record_case()) {
      case pb::TraceRecord::kHeader: return header(at, where);
      case pb::TraceRecord::kEntry: return entry(at, where);
      case pb::TraceRecord::kFooter: return footer(at, where);
      case pb::TraceRecord::RECORD_NOT_SET: break;
    }
    return TraceError{at, where + "an empty record (no header, entry or footer)"};
  }

  /// @return std::nullopt when the trace ended with its footer, otherwise why it is incomplete.
  std::optional<TraceError> finish(std::size_t at) const {
    if (expect_ == Expect::end) return std::nullopt;
    if (expect_ == Expect::header) return TraceError{at, "trace ends before its header", false};
    if (!run_ || !run_->any_entry()) {
      return TraceError{at, "trace ends after its header without its end record (footer): incomplete", true};
    }
    return TraceError{
        at,
        "trace ends after step " + std::to_string(run_->last_step()) + " without its end record (footer): incomplete",
        true};
  }

 private:
  std::optional<TraceError> header(std::size_t at, const std::string& where) {
    if (expect_ != Expect::header) return TraceError{at, where + "a second header"};
    auto header = codec::from_proto(record_.header());
    if (auto* problem = std::get_if<std::string>(&header)) return TraceError{at, where + "header: " + *problem};
    const auto& h = std::get<TraceHeader>(header);
    run_.emplace(h);
    expect_ = Expect::entry_or_footer;
    sink_.on_header(h);
    return std::nullopt;
  }
  std::optional<TraceError> entry(std::size_t at, const std::string& where) {
    if (expect_ == Expect::header) return TraceError{at, where + "an entry before the header"};
    auto entry = codec::from_proto(record_.entry());
    if (auto* problem = std::get_if<std::string>(&entry)) return TraceError{at, where + "entry: " + *problem};
    const auto& e = std::get<TraceEntry>(entry);
    if (auto problem = run_->admit(e)) return TraceError{at, where + "entry: " + *problem};
    sink_.on_entry(e);
    return std::nullopt;
  }
  std::optional<TraceError> footer(std::size_t at, const std::string& where) {
    if (expect_ == Expect::header) return TraceError{at, where + "a footer before the header"};
    auto events = codec::from_proto(record_.footer());
    if (auto* problem = std::get_if<std::string>(&events)) return TraceError{at, where + "footer: " + *problem};
    const auto& list = std::get<std::vector<TraceEvent>>(events);
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (auto problem = run_->check(list[i])) {
        return TraceError{at, where + "footer: event " + std::to_string(i) + ": " + *problem};
      }
    }
    expect_ = Expect::end;
    sink_.on_events(list);
    return std::nullopt;
  }

  TraceSink& sink_;
  Expect expect_ = Expect::header;
  std::optional<codec::RunCheck> run_;
  pb::TraceRecord record_;
};

template <typename Source>
std::optional<TraceError> decode(Source& source, TraceSink& sink) {
  if (source.at_end()) {
    if (source.failed()) return TraceError{0, source.failure()};
    return TraceError{0, "empty file: a trace starts with a header record"};
  }
  Decoder decoder(sink);
  for (std::size_t index = 0; !source.at_end(); ++index) {
    const std::size_t at = source.offset();
    const std::string where = "record " + std::to_string(index) + ": ";
    if (decoder.ended()) return TraceError{at, "bytes after the footer, which must be the last record"};
    const auto size = read_prefix(source);
    if (source.failed()) return TraceError{source.offset(), source.failure()};
    if (!size) return TraceError{at, where + "length prefix cut off or not a varint-32"};
    if (*size > max_record_bytes) {
      return TraceError{at, where + "length " + std::to_string(*size) + " exceeds the limit of " +
                                std::to_string(max_record_bytes) + " bytes"};
    }
    const std::string_view body = source.take(static_cast<std::size_t>(*size));
    if (source.failed()) return TraceError{source.offset(), source.failure()};
    if (body.size() < *size) {
      return TraceError{at, where + "truncated: " + std::to_string(*size) + " bytes announced, " +
                                std::to_string(body.size()) + " left"};
    }
    if (auto error = decoder.record(body, at, where)) return error;
  }
  if (source.failed()) return TraceError{source.offset(), source.failure()};
  return decoder.finish(source.offset());
}

/// Keeps everything: a whole Trace.
class Collect final : public TraceSink {
 public:
  void on_header(const TraceHeader& header) override { trace.header = header; }
  void on_entry(const TraceEntry& entry) override { trace.entries.push_back(entry); }
  void on_events(const std::vector<TraceEvent>& events) override { trace.events = events; }
  Trace trace;
};

/// Keeps only the entry count and the digest.
class Fingerprint final : public TraceSink {
 public:
  void on_header(const TraceHeader&) override {}
  void on_entry(const TraceEntry& entry) override {
    ++result.entries;
    digester.add(entry);
  }
  void on_events(const std::vector<TraceEvent>&) override {}
  TraceDigester digester;
  TraceFingerprint result;
};

}  // namespace

std::optional<TraceError> stream_trace(std::string_view bytes, TraceSink& sink) {
  ByteSource source(bytes);
  return decode(source, sink);
}

std::optional<TraceError> stream_trace_file(const std::string& path, TraceSink& sink) {
  auto opened = io::open_input(path, io::no_size_limit);
  if (auto* e = std::get_if<io::InputError>(&opened)) return TraceError{0, "cannot open: " + e->reason};
  FileSource source(std::get<io::InputFile>(std::move(opened)));
  return decode(source, sink);
}

std::variant<Trace, TraceError> parse_trace(std::string_view bytes) {
  Collect collect;
  if (auto error = stream_trace(bytes, collect)) return *error;
  return std::move(collect.trace);
}

std::variant<Trace, TraceError> read_trace(const std::string& path) {
  Collect collect;
  if (auto error = stream_trace_file(path, collect)) return *error;
  return std::move(collect.trace);
}

std::variant<TraceFingerprint, TraceError> fingerprint_of_file(const std::string& path) {
  Fingerprint fingerprint;
  if (auto error = stream_trace_file(path, fingerprint)) return *error;
  fingerprint.result.digest = fingerprint.digester.value();
  return fingerprint.result;
}

}  // namespace row::trace
