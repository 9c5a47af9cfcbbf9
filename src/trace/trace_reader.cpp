// parse_trace and read_trace: bytes into a checked Trace, or the first problem with its offset.
#include <fstream>
#include <sstream>

#include "row/trace/trace.hpp"
#include "trace_codec.hpp"

namespace row::trace {
namespace {

/// A varint-32 length prefix at bytes[pos...]: its value and its width, or std::nullopt when it is cut off or
/// longer than 5 bytes (or wider than 32 bits).
struct Prefix {
  std::uint64_t value = 0;
  std::size_t width = 0;
};
std::optional<Prefix> read_prefix(std::string_view bytes, std::size_t pos) noexcept {
  Prefix p;
  for (unsigned shift = 0; shift < 35; shift += 7) {
    if (pos + p.width >= bytes.size()) return std::nullopt;
    const auto byte = static_cast<unsigned char>(bytes[pos + p.width]);
    ++p.width;
    p.value |= static_cast<std::uint64_t>(byte & 0x7Fu) << shift;
    if ((byte & 0x80u) == 0) {
      if (p.value > 0xFFFFFFFFu) return std::nullopt;
      return p;
    }
  }
  return std::nullopt;
}

// What the next record may be.
enum class Expect : std::uint8_t { header, entry_or_footer, end };

}  // namespace

std::variant<Trace, TraceError> parse_trace(std::string_view bytes) {
  if (bytes.empty()) return TraceError{0, "empty file: a trace starts with a header record"};
  Trace trace;
  Expect expect = Expect::header;
  std::size_t pos = 0;
  std::size_t index = 0;
  pb::TraceRecord record;
  while (pos < bytes.size()) {
    const std::size_t at = pos;
    const std::string where = "record " + std::to_string(index) + ": ";
    if (expect == Expect::end) return TraceError{at, "bytes after the footer, which must be the last record"};
    const auto prefix = read_prefix(bytes, pos);
    if (!prefix) return TraceError{at, where + "length prefix cut off or not a varint-32"};
    if (prefix->value > max_record_bytes) {
      return TraceError{at, where + "length " + std::to_string(prefix->value) + " exceeds the limit of " +
                                std::to_string(max_record_bytes) + " bytes"};
    }
    pos += prefix->width;
    const auto size = static_cast<std::size_t>(prefix->value);
    if (size > bytes.size() - pos) {
      return TraceError{at, where + "truncated: " + std::to_string(size) + " bytes announced, " +
                                std::to_string(bytes.size() - pos) + " left"};
    }
    record.Clear();
    if (!record.ParseFromArray(bytes.data() + pos, static_cast<int>(size))) {
      return TraceError{at, where + "not a TraceRecord"};
    }
    pos += size;
    ++index;
    switch (record.record_case()) {
      case pb::TraceRecord::kHeader: {
        if (expect != Expect::header) return TraceError{at, where + "a second header"};
        auto header = codec::from_proto(record.header());
        if (auto* problem = std::get_if<std::string>(&header)) return TraceError{at, where + "header: " + *problem};
        trace.header = std::get<TraceHeader>(std::move(header));
        expect = Expect::entry_or_footer;
        break;
      }
      case pb::TraceRecord::kEntry: {
        if (expect == Expect::header) return TraceError{at, where + "an entry before the header"};
        auto entry = codec::from_proto(record.entry());
        if (auto* problem = std::get_if<std::string>(&entry)) return TraceError{at, where + "entry: " + *problem};
        trace.entries.push_back(std::get<TraceEntry>(std::move(entry)));
        break;
      }
      case pb::TraceRecord::kFooter: {
        if (expect == Expect::header) return TraceError{at, where + "a footer before the header"};
        auto events = codec::from_proto(record.footer());
        if (auto* problem = std::get_if<std::string>(&events)) return TraceError{at, where + "footer: " + *problem};
        trace.events = std::get<std::vector<TraceEvent>>(std::move(events));
        expect = Expect::end;
        break;
      }
      case pb::TraceRecord::RECORD_NOT_SET:
        return TraceError{at, where + "an empty record (no header, entry or footer)"};
    }
  }
  return trace;
}

std::variant<Trace, TraceError> read_trace(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return TraceError{0, "cannot open " + path};
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return TraceError{0, "cannot read " + path};
  return parse_trace(bytes.str());
}

}  // namespace row::trace
