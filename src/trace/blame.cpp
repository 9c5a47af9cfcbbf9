// blame / blame_text: the referee's collisions and violations, and who broke the right-of-way first.
#include <algorithm>
#include <sstream>

#include "row/trace/summary.hpp"

namespace row::trace {
namespace {

// As the referee judges (row/vehicle/referee.hpp): a violation counts against a collision when one of the two
// colliding vehicles committed it.
bool committed_by_either(const TraceEvent& violation, const TraceEvent& collision) {
  return !violation.vehicle.empty() && (violation.vehicle == collision.vehicle || violation.vehicle == collision.other);
}

std::string event_line(const TraceEvent& e) {
  std::string line = seconds_text(e.time) + " s  " + e.kind + "  ";
  if (e.kind == "collision") {
    line += e.vehicle + " hit " + e.other;
  } else {
    line += e.vehicle + (e.other.empty() ? std::string() : " against " + e.other);
  }
  if (!e.detail.empty()) line += ": " + e.detail;
  return line;
}

}  // namespace

Blame blame(const Trace& trace) {
  Blame b;
  for (const TraceEvent& e : trace.events) {
    if (e.kind == "collision" || e.kind == "violation") b.incidents.push_back(e);
  }
  std::stable_sort(b.incidents.begin(), b.incidents.end(),
                   [](const TraceEvent& x, const TraceEvent& y) { return x.time < y.time; });
  for (const TraceEvent& c : b.incidents) {
    if (c.kind != "collision") continue;
    std::optional<TraceEvent> first;
    for (const TraceEvent& v : b.incidents) {
      if (v.time > c.time) break;
      if (v.kind == "violation" && committed_by_either(v, c)) {
        first = v;
        break;
      }
    }
    b.collisions.emplace_back(c, first);
  }
  return b;
}

std::string blame_text(const Trace& trace) {
  const Blame b = blame(trace);
  std::ostringstream o;
  for (const TraceEvent& e : b.incidents) o << event_line(e) << '\n';
  if (b.collisions.empty()) {
    o << "no collision\n";
    return o.str();
  }
  for (const auto& [collision, first] : b.collisions) {
    o << "collision of " << collision.vehicle << " and " << collision.other << " at " << seconds_text(collision.time)
      << " s: ";
    if (first) {
      o << first->vehicle << " broke the right-of-way first (" << (first->detail.empty() ? "violation" : first->detail)
        << " at " << seconds_text(first->time) << " s"
        << (first->other.empty() ? std::string() : ", against " + first->other) << ")\n";
    } else {
      o << "no right-of-way violation recorded before it\n";
    }
  }
  return o.str();
}

namespace {

/// Keeps the header and the events only: blame needs no entry.
class EventsSink final : public TraceSink {
 public:
  void on_header(const TraceHeader& header) override { trace.header = header; }
  void on_entry(const TraceEntry&) override {}
  void on_events(const std::vector<TraceEvent>& events) override { trace.events = events; }
  Trace trace;
};

}  // namespace

std::variant<std::string, TraceError> blame_text_of_file(const std::string& path) {
  EventsSink sink;
  if (auto error = stream_trace_file(path, sink)) return *error;
  return blame_text(sink.trace);
}

}  // namespace row::trace
