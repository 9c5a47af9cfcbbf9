// summarize / summary_text: the numbers of a trace.
#include "row/trace/summary.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace row::trace {
namespace {

using RequestKey = std::tuple<VehicleId, VehicleId, RequestId>;  // requester, addressee, id

struct Tally {
  std::map<VehicleId, MergeSummary> by_vehicle;
  std::vector<VehicleId> order;
  std::set<RequestKey> requests;
  std::set<RequestKey> answered;

  MergeSummary& of(const VehicleId& id) {
    auto [it, inserted] = by_vehicle.try_emplace(id);
    if (inserted) {
      it->second.vehicle = id;
      order.push_back(id);
    }
    return it->second;
  }

  void add(const MergeStatus& s) {
    MergeSummary& m = of(s.vehicle);
    m.last_reason = s.reason;
    switch (s.phase) {
      case MergePhase::started:
        if (!m.started_at) m.started_at = s.stamp;
        if (m.outcome != "completed") m.outcome = "unfinished";
        break;
      case MergePhase::completed:
        m.outcome = "completed";
        if (!m.completed_at) m.completed_at = s.stamp;
        break;
      case MergePhase::returned:
        ++m.returns;
        if (m.outcome != "completed") m.outcome = "returned";
        break;
      case MergePhase::aborted:
        if (m.outcome != "completed") m.outcome = "aborted";
        break;
      case MergePhase::declined:  // a negotiation that ended without a move: the outcome so far stands
        break;
    }
  }
};

std::string lane_text(LaneIndex l) { return "L" + std::to_string(l); }

}  // namespace

std::string seconds_text(Time t) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3f", to_seconds(t));
  return buf;
}

namespace {

/// The numbers of a trace, one entry at a time: memory grows with the requests, not with the states.
class Summarizer {
 public:
  explicit Summarizer(const TraceHeader& header) {
    for (const TraceVehicle& v : header.vehicles) {
      if (v.role != "merging") continue;
      tally_.of(v.id);
      targets_[v.id] = v.target_lane;
    }
  }

  void add(const TraceEntry& entry) {
    const auto& [step, message] = entry;
    // Distinct steps: the reader hands on steps that never go back, so a new step is one that differs from the last.
    if (s_.steps == 0 || step != last_seen_) ++s_.steps;
    s_.first_step = started_ ? std::min(s_.first_step, step) : step;
    s_.last_step = started_ ? std::max(s_.last_step, step) : step;
    started_ = true;
    last_seen_ = step;
    const auto topic = static_cast<std::size_t>(topic_of(message));
    if (topic < s_.per_topic.size()) ++s_.per_topic[topic];
    if (const auto* v = std::get_if<VehicleState>(&message)) {
      s_.last_stamp = std::max(s_.last_stamp, v->stamp);
      const auto target = targets_.find(v->id);
      if (target != targets_.end() && v->lane == target->second && v->target_lane == v->lane) {
        const auto [it, fresh] = done_.emplace(v->id, v->stamp);
        if (!fresh && v->stamp < it->second) it->second = v->stamp;
      }
    } else if (const auto* r = std::get_if<MergeRequest>(&message)) {
      ++tally_.of(r->from).requests;
      tally_.requests.insert({r->from, r->to, r->request_id});
    } else if (const auto* a = std::get_if<MergeResponse>(&message)) {
      // A response counts once per request, for the requester it names, and only from the addressee.
      if (!tally_.requests.count({a->to, a->from, a->request_id})) return;
      if (!tally_.answered.insert({a->to, a->from, a->request_id}).second) return;
      MergeSummary& m = tally_.of(a->to);
      ++(a->decision == Decision::consent ? m.consents : m.rejects);
    } else if (const auto* st = std::get_if<MergeStatus>(&message)) {
      // A completed status the states (so far) contradict is a claim, not an outcome.
      if (st->phase == MergePhase::completed && (targets_.count(st->vehicle) == 0 || done_.count(st->vehicle) == 0)) {
        s_.contradicted.push_back(*st);
        return;
      }
      tally_.add(*st);
    }
  }

  TraceSummary result() const {
    TraceSummary s = s_;
    Tally tally = tally_;
    for (const auto& key : tally.requests) {
      if (!tally.answered.count(key)) ++tally.of(std::get<0>(key)).timed_out;
    }
    for (const auto& [id, at] : done_) {  // completed is what the states show, at the stamp of the first
      MergeSummary& m = tally.of(id);
      m.outcome = "completed";
      m.completed_at = at;
    }
    for (const VehicleId& id : tally.order) s.merges.push_back(tally.by_vehicle.at(id));
    return s;
  }

 private:
  TraceSummary s_;
  Tally tally_;
  std::map<VehicleId, LaneIndex> targets_;  // merging vehicle -> its target lane
  std::map<VehicleId, Time> done_;          // merging vehicle -> the stamp of its first state in its target lane
  std::int64_t last_seen_ = 0;
  bool started_ = false;
};

std::string summary_text(const TraceHeader& h, const TraceSummary& s, std::size_t entries,
                         const std::vector<TraceEvent>& trace_events, std::uint64_t digest);

/// summary_text as a stream: keeps the header, the numbers and the events, not the entries.
class SummarySink final : public TraceSink {
 public:
  void on_header(const TraceHeader& header) override {
    header_ = header;
    summarizer_.emplace(header);
  }
  void on_entry(const TraceEntry& entry) override {
    summarizer_->add(entry);
    digester_.add(entry);
    ++entries_;
  }
  void on_events(const std::vector<TraceEvent>& events) override { events_ = events; }
  bool has_header() const { return summarizer_.has_value(); }
  std::string text() const {
    return summary_text(header_, summarizer_->result(), entries_, events_, digester_.value());
  }

 private:
  TraceHeader header_;
  std::optional<Summarizer> summarizer_;
  TraceDigester digester_;
  std::size_t entries_ = 0;
  std::vector<TraceEvent> events_;
};

}  // namespace

TraceSummary summarize(const Trace& trace) {
  Summarizer summarizer(trace.header);
  for (const auto& entry : trace.entries) summarizer.add(entry);
  return summarizer.result();
}

std::string summary_text(const Trace& trace) {
  return summary_text(trace.header, summarize(trace), trace.entries.size(), trace.events, trace_digest(trace));
}

std::variant<std::string, TraceError> summary_text_of_file(const std::string& path) {
  SummarySink sink;
  if (auto error = stream_trace_file(path, sink)) return *error;
  return sink.text();
}

FileSummary summarize_file(const std::string& path) {
  SummarySink sink;
  FileSummary out;
  out.error = stream_trace_file(path, sink);
  if (!out.error || (out.error->incomplete && sink.has_header())) out.text = sink.text();
  return out;
}

namespace {

std::string summary_text(const TraceHeader& h, const TraceSummary& s, std::size_t entries,
                         const std::vector<TraceEvent>& trace_events, std::uint64_t digest) {
  std::ostringstream o;
  o << "trace: scenario '" << h.scenario << "', seed " << h.seed << ", vendor " << (h.vendor.empty() ? "-" : h.vendor)
    << ", step " << seconds_text(h.step) << " s, until " << seconds_text(h.until) << " s, schema " << h.schema_version
    << '\n';
  // Driving vehicles grouped by lane and responder: first and last id of each group.
  std::map<std::pair<LaneIndex, std::string>, std::vector<VehicleId>> driving;
  std::size_t merging = 0;
  for (const TraceVehicle& v : h.vehicles) {
    if (v.role == "merging") {
      ++merging;
    } else {
      driving[{v.lane, v.responder}].push_back(v.id);
    }
  }
  o << "vehicles: " << h.vehicles.size() << " (" << merging << " merging, " << h.vehicles.size() - merging
    << " driving)\n";
  for (const TraceVehicle& v : h.vehicles) {
    if (v.role != "merging") continue;
    o << "  " << v.id << "  merging " << lane_text(v.lane) << " -> " << lane_text(v.target_lane) << ", strategy "
      << (v.strategy.empty() ? "-" : v.strategy) << '\n';
  }
  for (const auto& [group, ids] : driving) {
    o << "  " << ids.size() << " driving in " << lane_text(group.first) << ", responder "
      << (group.second.empty() ? "-" : group.second) << ": " << ids.front()
      << (ids.size() > 1 ? " .. " + ids.back() : std::string()) << '\n';
  }
  o << "steps: " << s.steps;
  if (s.steps > 0) o << " (" << s.first_step << " .. " << s.last_step << ")";
  o << ", last state at " << seconds_text(s.last_stamp) << " s\n";
  o << "entries: " << entries << '\n';
  for (std::size_t t = 0; t < s.per_topic.size(); ++t) {
    char line[64];
    std::snprintf(line, sizeof line, "  %-20s %8zu\n", topic_name(static_cast<Topic>(t)), s.per_topic[t]);
    o << line;
  }
  for (const MergeSummary& m : s.merges) {
    o << "merging vehicle " << m.vehicle << ": " << m.outcome;
    if (m.completed_at) o << ", time cost " << seconds_text(*m.completed_at) << " s";
    if (m.started_at) o << ", first lateral move at " << seconds_text(*m.started_at) << " s";
    o << '\n'
      << "  requests sent " << m.requests << ", consents " << m.consents << ", rejects " << m.rejects << ", timed out "
      << m.timed_out << ", returns " << m.returns;
    if (m.last_reason) o << ", last reason " << to_string(*m.last_reason);
    o << '\n';
  }
  if (!s.contradicted.empty()) {
    o << "claims that contradict the motion (not taken): " << s.contradicted.size() << '\n';
    constexpr std::size_t shown = 5;
    for (std::size_t i = 0; i < s.contradicted.size() && i < shown; ++i) {
      o << "  " << seconds_text(s.contradicted[i].stamp) << " s  " << s.contradicted[i].vehicle << " completed\n";
    }
    if (s.contradicted.size() > shown) o << "  ... and " << s.contradicted.size() - shown << " more\n";
  }
  o << "events: " << trace_events.size() << '\n';
  std::vector<TraceEvent> events = trace_events;
  std::stable_sort(events.begin(), events.end(),
                   [](const TraceEvent& a, const TraceEvent& b) { return a.time < b.time; });
  for (const TraceEvent& e : events) {
    o << "  " << seconds_text(e.time) << " s  " << e.kind;
    if (!e.vehicle.empty()) o << "  " << e.vehicle;
    if (!e.other.empty()) o << " / " << e.other;
    if (!e.detail.empty()) o << "  " << e.detail;
    o << '\n';
  }
  o << "digest: " << digest_hex(digest) << '\n';
  return o.str();
}

}  // namespace

}  // namespace row::trace
