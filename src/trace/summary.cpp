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

TraceSummary summarize(const Trace& trace) {
  TraceSummary s;
  Tally tally;
  for (const TraceVehicle& v : trace.header.vehicles) {
    if (v.role == "merging") tally.of(v.id);
  }
  std::set<std::int64_t> steps;
  for (const auto& [step, message] : trace.entries) {
    steps.insert(step);
    const auto topic = static_cast<std::size_t>(topic_of(message));
    if (topic < s.per_topic.size()) ++s.per_topic[topic];
    if (const auto* v = std::get_if<VehicleState>(&message)) {
      s.last_stamp = std::max(s.last_stamp, v->stamp);
    } else if (const auto* r = std::get_if<MergeRequest>(&message)) {
      ++tally.of(r->from).requests;
      tally.requests.insert({r->from, r->to, r->request_id});
    } else if (const auto* a = std::get_if<MergeResponse>(&message)) {
      // A response counts once per request, for the requester it names, and only from the addressee.
      if (!tally.requests.count({a->to, a->from, a->request_id})) continue;
      if (!tally.answered.insert({a->to, a->from, a->request_id}).second) continue;
      MergeSummary& m = tally.of(a->to);
      ++(a->decision == Decision::consent ? m.consents : m.rejects);
    } else if (const auto* st = std::get_if<MergeStatus>(&message)) {
      tally.add(*st);
    }
  }
  for (const auto& key : tally.requests) {
    if (!tally.answered.count(key)) ++tally.of(std::get<0>(key)).timed_out;
  }
  if (!steps.empty()) {
    s.steps = steps.size();
    s.first_step = *steps.begin();
    s.last_step = *steps.rbegin();
  }
  for (const VehicleId& id : tally.order) s.merges.push_back(tally.by_vehicle.at(id));
  return s;
}

std::string summary_text(const Trace& trace) {
  const TraceHeader& h = trace.header;
  const TraceSummary s = summarize(trace);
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
  o << "entries: " << trace.entries.size() << '\n';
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
  o << "events: " << trace.events.size() << '\n';
  std::vector<TraceEvent> events = trace.events;
  std::stable_sort(events.begin(), events.end(),
                   [](const TraceEvent& a, const TraceEvent& b) { return a.time < b.time; });
  for (const TraceEvent& e : events) {
    o << "  " << seconds_text(e.time) << " s  " << e.kind;
    if (!e.vehicle.empty()) o << "  " << e.vehicle;
    if (!e.other.empty()) o << " / " << e.other;
    if (!e.detail.empty()) o << "  " << e.detail;
    o << '\n';
  }
  o << "digest: " << digest_hex(trace_digest(trace)) << '\n';
  return o.str();
}

}  // namespace row::trace
