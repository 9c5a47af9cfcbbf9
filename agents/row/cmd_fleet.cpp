// row fleet: run a scenario as one process per vehicle over DDS, supervise it, print a summary.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <string>

#include "children.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "fleet_run.hpp"
#include "hosts_file.hpp"
#include "option_checks.hpp"
#include "plan_options.hpp"
#include "row/protocol/message_text.hpp"
#include "row/trace/trace.hpp"
#include "row/vehicle/strategy.hpp"
#include "signals.hpp"

namespace row::cli {
namespace {

/// @return the trace's file name when --trace is not given: `row-NAME-seedS-VENDOR.trace` in the working folder,
/// every byte of the scenario's name that is not [A-Za-z0-9._-] written as '_' (a name is free text: "../x" or "a/b"
/// must not put the trace in another folder), at most 200 bytes of it.
std::string default_trace_name(const scenario::Plan& plan) {
  std::string name = plan.name.substr(0, 200);
  for (char& c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '_' || (c == '.' && &c != &name.front());
    if (!keep) c = '_';
  }
  return "row-" + name + "-seed" + std::to_string(plan.seed) + "-" + plan.vendor + ".trace";
}

/// The outcome is what the states show: completed once they show the vehicle in its target lane; otherwise the
/// last status the judge took.
const char* outcome_of(const fleet::MergeTally& t, const std::optional<Time>& completed_at) {
  if (completed_at) return to_string(MergePhase::completed);
  if (!t.last_status) return "no move";
  return to_string(t.last_status->phase);
}

/// What the judge did not take: statuses that contradict the motion, uncounted answers, foreign vehicle ids.
void print_untaken(const scenario::Plan& plan, const fleet::RunJudge& judge, const FleetResult& r) {
  constexpr std::size_t shown = 5;  // lines per list; a forger writes every step
  auto more = [&](std::size_t n) {
    if (n > shown) std::printf("  ... and %zu more\n", n - shown);
  };
  const auto& states = judge.contradicted_states();
  if (!states.empty()) {
    std::printf("\nStates that contradict the motion (not judged): %zu\n", states.size());
    for (std::size_t i = 0; i < states.size() && i < shown; ++i) {
      const auto& c = states[i];
      std::printf("  at %.1f s: %s at %.1f m in lane %d, where its motion puts it at %.1f m\n",
                  to_seconds(c.state.stamp), c.state.id.c_str(), c.state.position_m, c.state.lane, c.expected_m);
    }
    more(states.size());
  }
  const auto& claims = judge.contradicted();
  if (!claims.empty()) {
    std::printf("\nClaims that contradict the motion (not taken): %zu\n", claims.size());
    for (std::size_t i = 0; i < claims.size() && i < shown; ++i) {
      const auto& c = claims[i];
      std::printf("  at %.1f s: %s %s (%s): %s\n", to_seconds(c.status.stamp), c.status.vehicle.c_str(),
                  to_string(c.status.phase), to_string(c.status.reason), c.why.c_str());
    }
    more(claims.size());
  }
  const auto& answers = judge.tally().uncounted();
  if (!answers.empty()) {
    std::printf("\nAnswers not counted (from a vehicle not addressed, or to no request seen): %zu\n", answers.size());
    for (std::size_t i = 0; i < answers.size() && i < shown; ++i) {
      const auto& u = answers[i];
      std::printf("  at %.1f s: %s from %s to %s's request %u, %s\n", to_seconds(u.answer.sent_at),
                  to_string(u.answer.decision), u.answer.from.c_str(), u.answer.to.c_str(),
                  static_cast<unsigned>(u.answer.request_id),
                  u.addressee ? ("addressed to " + *u.addressee).c_str() : "a request never seen");
    }
    more(answers.size());
  }
  std::vector<VehicleId> foreign = r.foreign;  // lockstep: kept out of the steps; real time: the judge's
  for (const auto& id : judge.foreign()) {
    if (std::find(foreign.begin(), foreign.end(), id) == foreign.end()) foreign.push_back(id);
  }
  if (!foreign.empty()) {
    std::string ids;
    for (const auto& id : foreign) ids += (ids.empty() ? "" : ", ") + id;
    std::printf("\nForeign participant/vehicle on domain %d (not in the scenario, not judged): %s\n", plan.domain_id,
                ids.c_str());
  }
}

/// Beside the summary of a run without DDS Security: what it trusts (docs/fleet.md).
void print_trust(const scenario::Plan& plan, bool secure) {
  if (secure || plan.vendor == "inproc") return;
  std::printf(
      "Trust: without --secure this run trusts every participant on domain %d: any of them can write as any "
      "vehicle; DDS Security (--secure DIR, docs/security.md) is what stops forged vehicles and messages\n",
      plan.domain_id);
}

void print_summary(const scenario::Plan& plan, const FleetResult& r, const fleet::RunJudge& judge) {
  const fleet::RunTally& tally = judge.tally();
  const Referee& referee = judge.referee();
  const double simulated = to_seconds(plan.step * r.steps);
  std::printf("Run: %s after %lld steps (%.1f s simulated) in %.2f s wall",
              r.end == FleetResult::End::completed ? "completed" : "ENDED EARLY", static_cast<long long>(r.steps),
              simulated, r.wall_s);
  if (r.wall_s > 0.0) std::printf(" (%.0fx real time)", simulated / r.wall_s);
  std::printf("\n");
  if (!r.why.empty()) std::printf("  reason: %s\n", r.why.c_str());
  for (const auto& line : r.vehicle_exits) std::printf("  %s\n", line.c_str());
  for (const auto& l : r.lost) {
    std::printf("  lost %s at step %lld (t = %.1f s): %s; the run went on without it\n", l.id.c_str(),
                static_cast<long long>(l.step), to_seconds(plan.step * l.step), l.why.c_str());
  }

  std::printf("\nMerging vehicles:\n  %-10s %-8s %-10s %8s %9s %10s %9s %10s %8s\n", "vehicle", "strategy", "outcome",
              "time_s", "requests", "consented", "rejected", "timed_out", "returns");
  for (const auto& v : plan.vehicles) {
    if (v.setup.role != Role::merging) continue;
    const auto it = tally.tallies().find(v.setup.id);
    const fleet::MergeTally t = it == tally.tallies().end() ? fleet::MergeTally{} : it->second;
    const auto completed_at = judge.completed_at(v.setup.id);
    char time[16] = "-";
    if (completed_at) std::snprintf(time, sizeof time, "%.1f", to_seconds(*completed_at));
    std::printf("  %-10s %-8s %-10s %8s %9u %10u %9u %10u %8u\n", v.setup.id.c_str(), to_string(v.setup.strategy),
                outcome_of(t, completed_at), time, t.requests, t.consents, t.rejects, t.unanswered, t.returns);
  }
  print_untaken(plan, judge, r);
  std::printf("\nCollisions: %s\n", referee.collisions().empty() ? "none" : "");
  for (const auto& c : referee.collisions()) {
    std::printf("  at %.1f s: %s ran into %s; ", to_seconds(c.collision.at), c.collision.rear.c_str(),
                c.collision.front.c_str());
    if (c.first_violation) {
      std::printf("first to break the right-of-way: %s (%s against %s at %.1f s: %s)\n",
                  c.first_violation->vehicle.c_str(), to_string(c.first_violation->kind),
                  c.first_violation->against.c_str(), to_seconds(c.first_violation->at),
                  c.first_violation->detail.c_str());
    } else {
      std::printf("no right-of-way violation preceded it\n");
    }
  }
  std::printf("Right-of-way violations: %zu\n", referee.violations().size());
  for (const auto& v : referee.violations()) {
    std::printf("  at %.1f s: %s %s of %s (%s)\n", to_seconds(v.at), v.vehicle.c_str(), to_string(v.kind),
                v.against.c_str(), v.detail.c_str());
  }
  if (!r.lost.empty()) {  // of the violations above: moves into the area of a vehicle the run lost
    std::printf("Moves into a lost vehicle's area: %zu (lost vehicles judged at their last speed: %zu)\n",
                judge.lost_area_entries(), judge.referee().lost_states().size());
  }
}

std::optional<trace::TraceWriter> open_recorder(const std::string& path, const scenario::Plan& plan) {
  auto opened = trace::TraceWriter::open(path);
  if (auto* error = std::get_if<std::string>(&opened)) {
    std::fprintf(stderr, "row fleet: %s\n", error->c_str());
    return std::nullopt;
  }
  auto writer = std::get<trace::TraceWriter>(std::move(opened));
  trace::TraceHeader h;
  h.scenario = plan.name;
  h.seed = plan.seed;
  h.vendor = plan.vendor;
  h.step = plan.step;
  h.until = plan.until;
  h.params = plan.params;
  for (const auto& v : plan.vehicles) h.vehicles.push_back(trace::to_trace_vehicle(v.setup));
  if (auto error = writer.write_header(h)) {
    std::fprintf(stderr, "row fleet: trace: %s\n", error->c_str());
    return std::nullopt;
  }
  return writer;
}

void print_expectations(const scenario::Plan& plan, const std::vector<std::string>& unmet) {
  if (!plan.expect.any()) return;
  if (unmet.empty()) {
    std::printf("Expectations of the scenario: all met\n");
    return;
  }
  std::printf("Expectations of the scenario: %zu NOT MET\n", unmet.size());
  for (const auto& line : unmet) std::printf("  %s\n", line.c_str());
}

std::vector<trace::TraceEvent> events_of(const fleet::RunJudge& judge, const FleetResult& r,
                                         const std::vector<std::string>& unmet) {
  const Referee& referee = judge.referee();
  std::vector<trace::TraceEvent> events;
  for (const auto& l : r.lost) {
    events.push_back({fleet::step_time(l.step, judge.plan().step), "vehicle_lost", l.id, "", l.why});
  }
  for (const auto& line : unmet) events.push_back({Time{}, "expectation_unmet", "", "", line});
  for (const auto& v : referee.violations()) {
    events.push_back({v.at, "violation", v.vehicle, v.against, std::string(to_string(v.kind)) + ": " + v.detail});
  }
  for (const auto& c : referee.collisions()) {
    std::string detail = "no right-of-way violation preceded it";
    if (c.first_violation) {
      detail = "first to break the right-of-way: " + c.first_violation->vehicle + " (" +
               to_string(c.first_violation->kind) + ")";
    }
    events.push_back({c.collision.at, "collision", c.collision.rear, c.collision.front, detail});
  }
  if (r.end != FleetResult::End::completed) events.push_back({Time{}, "run_ended_early", "", "", r.why});
  for (std::size_t i = 0; i < r.vehicle_exits.size(); ++i) {  // stamped with the run time the exit was seen at
    const Time at = i < r.vehicle_exit_times.size() ? r.vehicle_exit_times[i] : Time{};
    events.push_back({at, "vehicle_exit", "", "", r.vehicle_exits[i]});
  }
  return events;
}

/// `--watch`: the negotiation messages of step k, one line each on stderr, flushed (a test or a person waits on them).
void watch_step(fleet::Step k, const std::vector<Message>& messages) {
  for (const auto& m : messages) {
    if (std::holds_alternative<VehicleState>(m) || std::holds_alternative<ClockTick>(m) ||
        std::holds_alternative<StepReport>(m)) {
      continue;
    }
    std::fprintf(stderr, "watch: step %lld: %s\n", static_cast<long long>(k), to_text(m).c_str());
  }
  std::fflush(stderr);
}

void print_trace_line(const std::string& path) {
  const auto read = trace::fingerprint_of_file(path);  // a stream: bounded memory however long the run
  if (const auto* t = std::get_if<trace::TraceFingerprint>(&read)) {
    std::printf("Trace: %s (%zu entries, digest %s)\n", path.c_str(), t->entries, trace::digest_hex(t->digest).c_str());
  } else {
    std::printf("Trace: %s is unreadable: %s\n", path.c_str(), to_string(std::get<trace::TraceError>(read)).c_str());
  }
}

/// @return why `plan` cannot be split over hosts, or nullopt.
std::optional<std::string> split_problem(const scenario::Plan& plan) {
  if (plan.vendor == "inproc") return std::string{"a split fleet needs a DDS vendor, not inproc"};
  if (plan.clock != scenario::ClockMode::lockstep) {
    return std::string{
        "a split fleet runs lockstep scenarios only (real time would need one epoch and synchronised "
        "clocks on every host)"};
  }
  return std::nullopt;
}

/// `row fleet`'s options.
struct FleetOptions {
  PlanOptions plan;
  bool quiet = false;
  bool watch = false;
  bool no_spawn = false;
  std::string vendor_config;
  std::string trace;
  double startup_s = 20.0;
  double step_s = 10.0;
  double loss_s = 5.0;
  double spawn_interval_s = 0.0;
  std::string hosts;
  std::size_t part = 0;
};

/// Registers `row fleet` and its options on `app`. @return the subcommand.
CLI::App* add_fleet_options(CLI::App& app, FleetOptions& options) {
  CLI::App* cmd = app.add_subcommand("fleet", "Run a scenario as a fleet of vehicle processes over DDS");
  options.plan.add_to(*cmd, true);
  cmd->add_flag("--quiet", options.quiet, "no progress line");
  cmd->add_flag("--watch", options.watch,
                "print each negotiation message (intent, request, response, status) on stderr "
                "as the fleet records it: `watch: step K: TEXT`");
  cmd->add_flag("--no-spawn", options.no_spawn,
                "start no vehicle processes: they are started elsewhere (containers, other hosts) with `row vehicle`");
  cmd->add_option("--vendor-config", options.vendor_config, "a vendor XML file for the fleet's own participant");
  cmd->add_option("--trace", options.trace,
                  "where to record the run (default: row-<scenario>-seed<seed>-<vendor>.trace)");
  cmd->add_option("--startup-bound", options.startup_s, "every vehicle must join within this, wall s")
      ->capture_default_str()
      ->check(duration_s());
  cmd->add_option("--step-bound", options.step_s, "every vehicle must report a step within this, wall s")
      ->capture_default_str()
      ->check(duration_s());
  cmd->add_option("--loss-bound", options.loss_s,
                  "a vehicle silent this long while others report is lost and the run goes on without it, wall s")
      ->capture_default_str()
      ->check(duration_s());
  cmd->add_option("--spawn-interval", options.spawn_interval_s,
                  "lockstep: wall s between starting two vehicles of this host (0: all at once); large fleets join "
                  "faster a few at a time (docs/deployment.md)")
      ->capture_default_str()
      ->check(finite_in(0.0, 60.0));
  auto* hosts = cmd->add_option("--hosts", options.hosts,
                                "a hosts file (idl/row/hosts.proto): one lockstep run split over several hosts, "
                                "`row fleet --hosts FILE --part K` on host K (docs/deployment.md)");
  cmd->add_option("--part", options.part,
                  "with --hosts: the part this host runs; part 0 also runs the clock master, the referee and the "
                  "recorder, every other part only its vehicles")
      ->needs(hosts)
      ->capture_default_str()
      ->transform(integer_in(0, 100000));
  cmd->footer(
      "Exit codes: 0 the run completed without collision, 1 a collision happened, 3 a vehicle failed or "
      "the fleet stalled, 4 interrupted, 5 the scenario's expectations were not met, 2 usage error (one "
      "line), bad scenario or set-up (docs/fleet.md).");
  return cmd;
}

/// `--hosts FILE --part K`: this host's share of the run, into `mine`; the file's network unless the command line
/// gives one. @return false when the file or the part is refused (said on stderr).
bool load_host_part(const FleetOptions& options, const scenario::Plan& plan, PlanOptions& child,
                    std::optional<HostPart>& mine) {
  if (!options.hosts.empty()) {
    if (auto problem = split_problem(plan)) {
      std::fprintf(stderr, "row fleet: --hosts: %s\n", problem->c_str());
      return false;
    }
    const auto parts = load_hosts(options.hosts, plan);
    if (const auto* problems = std::get_if<std::vector<scenario::Problem>>(&parts)) {
      for (const auto& p : *problems) std::fprintf(stderr, "row fleet: %s\n", to_string(p).c_str());
      return false;
    }
    const auto& all = std::get<std::vector<HostPart>>(parts);
    if (options.part >= all.size()) {
      std::fprintf(stderr, "row fleet: --part %zu: %s has parts 0 to %zu\n", options.part, options.hosts.c_str(),
                   all.size() - 1);
      return false;
    }
    mine = all[options.part];
    if (!child.network) child.network = mine->network;  // the command line wins over the file
  }
  return true;
}

/// The first lines of `row fleet`: the run, and with --hosts this host's part.
void print_run_header(const FleetOptions& options, const scenario::Plan& plan, const PlanOptions& child,
                      const std::optional<HostPart>& mine) {
  std::printf("row fleet: scenario %s, %zu vehicles, vendor %s, %s steps of %.3f s for %.1f s, seed %llu, domain %d\n",
              plan.name.c_str(), plan.vehicles.size(), plan.vendor.c_str(),
              plan.clock == scenario::ClockMode::lockstep ? "lockstep" : "real-time", to_seconds(plan.step),
              to_seconds(plan.until), static_cast<unsigned long long>(plan.seed), plan.domain_id);
  if (mine) {
    std::string ids;
    for (const auto i : mine->vehicles) ids += (ids.empty() ? "" : ", ") + plan.vehicles[i].setup.id;
    std::printf("row fleet: part %zu (%s) of %s: %zu vehicles (%s), network %s%s\n", options.part, mine->name.c_str(),
                options.hosts.c_str(), mine->vehicles.size(), ids.empty() ? "none" : ids.c_str(),
                child.network->c_str(), options.part == 0 ? "; the clock master, referee and recorder" : "");
  }
  std::fflush(stdout);
}

/// What run_fleet needs from the options: bounds, spawning, security, network, this host's vehicles.
FleetSettings fleet_settings(const FleetOptions& options, const PlanOptions& child,
                             const std::optional<HostPart>& mine) {
  FleetSettings settings;
  settings.vehicle_args = child.as_args();
  settings.self_exe = self_exe();
  settings.startup_bound = std::chrono::milliseconds{static_cast<long long>(options.startup_s * 1000)};
  settings.step_bound = std::chrono::milliseconds{static_cast<long long>(options.step_s * 1000)};
  settings.loss_bound = std::chrono::milliseconds{static_cast<long long>(options.loss_s * 1000)};
  settings.spawn_interval = std::chrono::milliseconds{static_cast<long long>(options.spawn_interval_s * 1000)};
  settings.progress = !options.quiet && ::isatty(2);
  settings.spawn = !options.no_spawn;
  settings.secure = options.plan.secure;           // docs/security.md
  settings.vendor_config = options.vendor_config;  // a progress line only where a person watches
  settings.network = child.network;
  if (mine) settings.own_vehicles = mine->vehicles;
  return settings;
}

/// `--part K` (K > 0): only this host's vehicles; the clock master, referee and recorder run on part 0.
int run_other_part(const FleetOptions& options, const scenario::Plan& plan, const FleetSettings& settings,
                   const std::atomic<bool>& stop) {
  const FleetResult r = run_part(plan, settings, stop);
  std::printf("Part %zu: %s after %.2f s wall\n", options.part,
              r.end == FleetResult::End::completed ? "every vehicle left" : r.why.c_str(), r.wall_s);
  for (const auto& line : r.vehicle_exits) std::printf("  %s\n", line.c_str());
  switch (r.end) {
    case FleetResult::End::completed: return to_int(ExitCode::ok);
    case FleetResult::End::interrupted: return to_int(ExitCode::interrupted);
    case FleetResult::End::setup_error: return to_int(ExitCode::usage);
    default: return to_int(ExitCode::run_failed);
  }
}

/// The exit code of a whole run: its end, a collision, a vehicle lost or exited unexpectedly, unmet expectations.
int fleet_exit_code(const scenario::Plan& plan, const FleetResult& r, const Referee& referee,
                    const std::vector<std::string>& unmet) {
  int code = to_int(ExitCode::run_failed);
  switch (r.end) {
    case FleetResult::End::completed:
      code = to_int(referee.collisions().empty() ? ExitCode::ok : ExitCode::failed);
      break;
    case FleetResult::End::interrupted: code = to_int(ExitCode::interrupted); break;
    case FleetResult::End::setup_error: code = to_int(ExitCode::usage); break;
    default: break;
  }
  // Vehicles lost mid-run fail the run unless the scenario expected to lose them.
  const bool lost_unexpected = std::any_of(r.lost.begin(), r.lost.end(), [&](const fleet::LostVehicle& l) {
    return std::find(plan.expect.lost.begin(), plan.expect.lost.end(), l.id) == plan.expect.lost.end();
  });
  const bool exits_unexpected = r.vehicle_exits.size() > r.lost.size();
  if (r.end == FleetResult::End::completed && (lost_unexpected || exits_unexpected))
    code = to_int(ExitCode::run_failed);
  if (code <= to_int(ExitCode::failed) && !unmet.empty()) code = to_int(ExitCode::unmet);
  return code;
}

/// What the trace writer refused during a run: counted, the first kept, reported once at the end (a forged or
/// malformed sample the writer's checks refuse is not recorded; the run goes on).
struct RecordingProblems {
  std::size_t count = 0;
  std::optional<std::string> first;
  void note(std::optional<std::string> problem) {
    if (!problem) return;
    ++count;
    if (!first) first = std::move(problem);
  }
  void report() const {
    if (count > 0)
      std::fprintf(stderr, "row fleet: trace: %zu write(s) refused, the first: %s\n", count, first->c_str());
  }
};

/// The run (part 0, or the whole run): recorded, judged, summarised. @return the exit code.
int run_whole(const FleetOptions& options, const scenario::Plan& plan, const FleetSettings& settings,
              const std::atomic<bool>& stop, const std::filesystem::path& scratch) {
  fleet::RunJudge judge(plan);
  const std::string trace_path = !options.trace.empty() ? options.trace : default_trace_name(plan);
  auto recorder = open_recorder(trace_path, plan);
  if (!recorder) return to_int(ExitCode::usage);
  RecordingProblems problems;
  const FleetResult r = run_fleet(
      plan, settings, stop,
      [&](fleet::Step k, const std::vector<Message>& messages) {
        for (const auto& m : messages) problems.note(recorder->write(k, m));
        if (options.watch) watch_step(k, messages);
        problems.note(recorder->flush());  // a fleet killed mid-run leaves a trace readable up to its last step
        judge.add_step(k, messages);
      },
      [&](const fleet::LostVehicle& l) { judge.add_lost(l); });  // before the step it was lost in is judged
  for (const auto& l : r.lost) judge.add_lost(l);
  if (!scratch.empty()) std::filesystem::remove_all(scratch);
  print_summary(plan, r, judge);
  const auto unmet = judge.unmet();
  print_expectations(plan, unmet);
  print_trust(plan, options.plan.secure.has_value());
  problems.note(recorder->write_events(events_of(judge, r, unmet)));  // refused: the trace lacks its footer
  problems.note(recorder->close());
  problems.report();
  print_trace_line(trace_path);
  return fleet_exit_code(plan, r, judge.referee(), unmet);
}

}  // namespace

void add_fleet(CLI::App& app, Context& context) {
  auto o = std::make_shared<FleetOptions>();
  CLI::App* cmd = add_fleet_options(app, *o);
  cmd->callback([o, &context] {
    const auto& stop = install_stop_handlers();
    context.exit_code = to_int(ExitCode::usage);
    auto plan = o->plan.load("row fleet");
    if (!plan) return;
    // Vehicles read the same scenario file: the built-in one is written out for them.
    PlanOptions child = o->plan;
    std::filesystem::path scratch;
    if (child.scenario.empty() && plan->vendor != "inproc") {
      scratch = std::filesystem::temp_directory_path() / ("row-fleet-" + std::to_string(::getpid()));
      std::filesystem::create_directories(scratch);
      child.scenario = (scratch / "default.textproto").string();
      std::ofstream(child.scenario) << scenario::default_scenario_text();
    }
    if (!child.domain) child.domain = plan->domain_id;
    std::optional<HostPart> mine;  // --hosts: this host's share
    if (!load_host_part(*o, *plan, child, mine)) return;
    print_run_header(*o, *plan, child, mine);
    const FleetSettings settings = fleet_settings(*o, child, mine);
    if (mine && o->part > 0) {
      context.exit_code = run_other_part(*o, *plan, settings, stop);
      if (!scratch.empty()) std::filesystem::remove_all(scratch);
      return;
    }
    context.exit_code = run_whole(*o, *plan, settings, stop, scratch);
  });
}

}  // namespace row::cli
