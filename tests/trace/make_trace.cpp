// make_trace OUT [SEED [FLOW [CONSENT [CAP_S [STRATEGY [RESPONDER]]]]]]: writes the trace of one in-process
// single-merge trial (row::sim::make_merge_world), with the referee's collisions and violations as events. Test-only.
#include <cstdlib>
#include <iostream>
#include <string>

#include "row/core/referee.hpp"
#include "row/sim/merge_trial.hpp"
#include "row/trace/trace.hpp"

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

}  // namespace

int main(int argc, char** argv) {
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
  for (const auto& v : world.vehicles()) header.vehicles.push_back(row::trace::to_trace_vehicle(v->setup()));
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
  const row::Vehicle& ego = *world.vehicles().front();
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
