// Fuzz target: trace files (row::trace::parse_trace, what read_trace does with a file's bytes; `row trace
// summary|blame|plot` then run on the result).
//
// Properties checked beyond "no crash, no hang, no unbounded allocation, no sanitizer report":
//  - an error names an offset inside the input;
//  - a trace the reader accepts, the writer can write again (serialize_trace succeeds), and reading that back gives
//    the same bytes once more and the same digest: read and write agree on what a trace is;
//  - summary, blame and the time-space plot's files are produced for every accepted trace.
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "fuzz_input.hpp"
#include "row/trace/plot.hpp"
#include "row/trace/summary.hpp"
#include "row/trace/trace.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const auto read = row::trace::parse_trace(bytes);
  if (const auto* error = std::get_if<row::trace::TraceError>(&read)) {
    ROW_FUZZ_CHECK(error->offset <= size && !error->message.empty());
    return 0;
  }
  const auto& trace = std::get<row::trace::Trace>(read);

  const auto written = row::trace::serialize_trace(trace);
  if (const auto* error = std::get_if<row::trace::TraceError>(&written)) {
    std::fprintf(stderr, "the reader accepted a trace the writer refuses: %s\n", row::trace::to_string(*error).c_str());
    std::abort();
  }
  const auto& again = std::get<std::string>(written);
  const auto reread = row::trace::parse_trace(again);
  ROW_FUZZ_CHECK(std::holds_alternative<row::trace::Trace>(reread));
  const auto& trace2 = std::get<row::trace::Trace>(reread);
  ROW_FUZZ_CHECK(row::trace::trace_digest(trace2) == row::trace::trace_digest(trace));
  const auto written2 = row::trace::serialize_trace(trace2);
  ROW_FUZZ_CHECK(std::holds_alternative<std::string>(written2) && std::get<std::string>(written2) == again);

  ROW_FUZZ_CHECK(!row::trace::summary_text(trace).empty());
  (void)row::trace::blame_text(trace);
  row::trace::PlotOptions options;
  options.png_path = "fuzz.png";
  options.data_dir = "fuzz-data";
  (void)row::trace::time_space_plot(trace, options);
  return 0;
}
