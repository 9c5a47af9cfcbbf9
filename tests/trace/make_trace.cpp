// make_trace OUT [SEED [FLOW [CONSENT [CAP_S [STRATEGY [RESPONDER]]]]]]: writes the trace of one in-process
// single-merge trial (row::sim::make_merge_world), with the referee's collisions and violations as events. Test-only.
// make_trace --hostile TRACE DIR: writes into DIR the crafted traces the reader must refuse, each one change away
// from the valid TRACE (tests/trace/CMakeLists.txt; copies in tests/fuzz/corpus/trace).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "row/trace.pb.h"

#include "row/sim/merge_trial.hpp"
#include "row/trace/trace.hpp"
#include "row/vehicle/referee.hpp"

namespace {

/// @return argv[i] as a number, or `fallback` when absent.
double arg(int argc, char** argv, int i, double fallback) { return i < argc ? std::atof(argv[i]) : fallback; }

row::trace::TraceEvent event_of(const row::Violation& v) {
  return {v.at, "violation", v.vehicle, v.against, std::string(row::to_string(v.kind)) + ": " + v.detail};
}

row::trace::TraceEvent event_of(const row::JudgedCollision& c) {
  std::string detail = c.first_violation ? "first violation by " + c.first_violation->vehicle : "no violation before";
  return {c.collision.at, "collision", c.collision.rear, c.collision.front, detail};
}

/// The records of a trace file (length-delimited TraceRecords), or empty when it is not one.
std::vector<row::pb::TraceRecord> records_of(const std::string& bytes) {
  std::vector<row::pb::TraceRecord> out;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    std::uint64_t size = 0;
    for (unsigned shift = 0; pos < bytes.size(); shift += 7) {
      const auto b = static_cast<unsigned char>(bytes[pos++]);
      size |= static_cast<std::uint64_t>(b & 0x7Fu) << shift;
      if ((b & 0x80u) == 0) break;
    }
    row::pb::TraceRecord r;
    if (size > bytes.size() - pos || !r.ParseFromArray(bytes.data() + pos, static_cast<int>(size))) return {};
    out.push_back(std::move(r));
    pos += size;
  }
  return out;
}

std::string bytes_of(const std::vector<row::pb::TraceRecord>& records) {
  std::string out;
  for (const auto& r : records) {
    std::string body = r.SerializeAsString();
    for (auto n = body.size();;) {
      const auto low = static_cast<unsigned char>(n & 0x7Fu);
      n >>= 7;
      out += static_cast<char>(n ? (low | 0x80u) : low);
      if (!n) break;
    }
    out += body;
  }
  return out;
}

/// @return the index of the first entry holding a vehicle state.
std::size_t first_state(const std::vector<row::pb::TraceRecord>& records) {
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].has_entry() && records[i].entry().has_vehicle_state()) return i;
  }
  return records.size();
}

int hostile(const std::string& trace, const std::string& dir) {
  std::ifstream in(trace, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const auto valid = records_of(text.str());
  const std::size_t state = first_state(valid);
  if (valid.size() < 4 || !valid.back().has_footer() || state >= valid.size() - 2) {
    std::cerr << "make_trace --hostile: " << trace << " is not a trace with states and a footer\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::vector<std::pair<std::string, std::vector<row::pb::TraceRecord>>> out;
  auto cut = valid;
  cut.pop_back();  // cut at a record boundary: no footer
  out.emplace_back("cut-at-record-boundary", cut);
  auto ghost = valid;
  ghost[state].mutable_entry()->mutable_vehicle_state()->set_id("ghost");
  out.emplace_back("unknown-vehicle", ghost);
  auto reversing = valid;
  reversing[state].mutable_entry()->mutable_vehicle_state()->set_speed_mps(-1e300);
  out.emplace_back("speed-minus-1e300", reversing);
  auto backwards = valid;
  backwards[backwards.size() - 2].mutable_entry()->set_step(-1);  // the last entry goes back to the initial states
  out.emplace_back("steps-backwards", backwards);
  auto event = valid;
  auto& e = *event.back().mutable_footer()->add_events();
  e.set_kind("collision");
  e.set_vehicle(valid[state].entry().vehicle_state().id());
  e.set_other("ghost");
  out.emplace_back("event-unknown-vehicle", event);
  for (const auto& [name, records] : out) {
    const std::string path = dir + "/hostile-" + name + ".trace";
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file << bytes_of(records);
    if (!file) {
      std::cerr << "make_trace --hostile: cannot write " << path << '\n';
      return 1;
    }
    std::cout << "wrote " << path << '\n';
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--hostile") return hostile(argv[2], argv[3]);
  if (argc < 2) {
    std::cerr << "usage: make_trace OUT [SEED [FLOW [CONSENT [CAP_S [new|rss [rational|probabilistic|human]]]]]]\n";
    return 2;
  }
  const auto seed = static_cast<std::uint64_t>(arg(argc, argv, 2, 1));
  row::sim::MergeTrialSetup setup;
  setup.flow_veh_h = arg(argc, argv, 3, 1200.0);
  setup.consent_probability = arg(argc, argv, 4, 0.5);
  setup.time_cap = row::from_seconds(arg(argc, argv, 5, 120.0));
  const std::string strategy = argc > 6 ? argv[6] : "new";
  const std::string responder = argc > 7 ? argv[7] : "probabilistic";
  setup.strategy = strategy == "rss" ? row::StrategyKind::rss : row::StrategyKind::new_strategy;
  setup.responder = responder == "human"      ? row::ResponderKind::human
                    : responder == "rational" ? row::ResponderKind::rational
                                              : row::ResponderKind::probabilistic;

  auto opened = row::trace::TraceWriter::open(argv[1]);
  if (auto* error = std::get_if<std::string>(&opened)) {
    std::cerr << "make_trace: " << *error << '\n';
    return 2;
  }
  auto& writer = std::get<row::trace::TraceWriter>(opened);
  row::sim::World world = row::sim::make_merge_world(setup, seed);

  row::trace::TraceHeader header;
  header.scenario = "merge_trial";
  header.seed = seed;
  header.vendor = "inproc";
  header.step = setup.step;
  header.until = setup.time_cap;
  header.params = setup.params;
  for (const auto& h : world.hosts()) header.vehicles.push_back(row::trace::to_trace_vehicle(h.vehicle().setup()));
  std::optional<std::string> error = writer.write_header(header);

  row::Referee referee(setup.params);
  const auto step_of = [&](row::Time t) { return t.count() / setup.step.count(); };
  for (const auto& s : world.states()) {
    if (!error) error = writer.write(step_of(s.stamp), s);
  }
  world.on_message = [&](const row::Message& m, row::Time t) {
    if (!std::holds_alternative<row::VehicleState>(m)) referee.observe(m);
    if (!error) error = writer.write(step_of(t), m);
  };
  const row::Vehicle& ego = world.hosts().front().vehicle();
  while (world.now() < setup.time_cap && !error) {
    world.step();
    referee.judge(world.now(), world.states());
    if (!referee.collisions().empty() || ego.strategy()->finished()) break;
  }
  std::vector<row::trace::TraceEvent> events;
  for (const auto& v : referee.violations()) events.push_back(event_of(v));
  for (const auto& c : referee.collisions()) events.push_back(event_of(c));
  if (!error) error = writer.write_events(events);
  if (!error) error = writer.close();
  if (error) {
    std::cerr << "make_trace: " << *error << '\n';
    return 1;
  }
  std::cout << "wrote " << argv[1] << ": " << writer.entries_written() << " entries, " << events.size() << " events\n";
  return 0;
}
