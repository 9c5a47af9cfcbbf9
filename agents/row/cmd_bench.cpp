// row bench latency|scale|lockstep: the benchmarks of docs/performance.md, a human table or one JSON object each.
// The measuring is in bench/ (row::bench); this file registers the commands, starts the child processes
// (`row bench peer`, hidden) and prints.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bench/histogram.hpp"
#include "bench/latency.hpp"
#include "bench/lockstep.hpp"
#include "bench/monotonic.hpp"
#include "bench/peer.hpp"
#include "bench/proc_stats.hpp"
#include "bench/scale.hpp"
#include "children.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "fleet_run.hpp"
#include "option_checks.hpp"
#include "plan_options.hpp"
#include "signals.hpp"

namespace row::cli {
namespace {

/// The benchmarks' children: `row bench peer ARGS`, each tracked by its pid, all ended and reaped on every path.
class PeerLauncher final : public bench::Launcher {
 public:
  std::optional<pid_t> start_peer(const std::string& name, const std::vector<std::string>& peer_args,
                                  std::string& error) override {
    std::vector<std::string> argv{exe_, "bench", "peer"};
    argv.insert(argv.end(), peer_args.begin(), peer_args.end());
    if (auto e = children_.spawn(name, argv)) {
      error = *e;
      return std::nullopt;
    }
    return children_.pids().back();
  }
  void stop_all() override { children_.end_all(std::chrono::milliseconds{5000}); }
  std::vector<std::string> exited() override {
    std::vector<std::string> names;
    for (const auto& e : children_.poll()) names.push_back(e.describe());
    return names;
  }

 private:
  std::string exe_ = self_exe();
  Children children_;  // its destructor ends whatever is still running
};

double load_now() { return bench::load_average_1m().value_or(-1.0); }

void print_json(const nlohmann::json& j) { std::printf("%s\n", j.dump().c_str()); }

int latency(const bench::LatencyOptions& o, bool json, const std::atomic<bool>& stop) {
  const double load_before = load_now();
  PeerLauncher launcher;
  auto measured = bench::run_latency(o, launcher, stop);
  launcher.stop_all();
  if (auto* why = std::get_if<std::string>(&measured)) {
    std::fprintf(stderr, "row bench latency: %s\n", why->c_str());
    return to_int(ExitCode::run_failed);
  }
  const auto& r = std::get<bench::LatencyResult>(measured);
  using bench::quantile;
  const auto& raw = r.raw.total_us;
  const auto& neg = r.negotiation.total_us;
  const double raw50 = quantile(raw, 0.5), raw99 = quantile(raw, 0.99);
  const double n50 = quantile(neg, 0.5), n90 = quantile(neg, 0.9), n99 = quantile(neg, 0.99), nmax = neg.back();
  const double ratio50 = n50 / raw50, ratio99 = n99 / raw99;
  if (json) {
    print_json({{"vendor", r.vendor},
                {"samples", neg.size()},
                {"raw_samples", raw.size()},
                {"background", r.background},
                {"raw_p50_us", raw50},
                {"raw_p90_us", quantile(raw, 0.9)},
                {"raw_p99_us", raw99},
                {"raw_max_us", raw.back()},
                {"negotiation_p50_us", n50},
                {"negotiation_p90_us", n90},
                {"negotiation_p99_us", n99},
                {"negotiation_max_us", nmax},
                {"ratio_p50", ratio50},
                {"ratio_p99", ratio99},
                {"raw_request_leg_p50_us", quantile(r.raw.request_leg_us, 0.5)},
                {"raw_response_leg_p50_us", quantile(r.raw.response_leg_us, 0.5)},
                {"negotiation_request_leg_p50_us", quantile(r.negotiation.request_leg_us, 0.5)},
                {"negotiation_response_leg_p50_us", quantile(r.negotiation.response_leg_us, 0.5)},
                {"raw_unanswered", r.raw_unanswered},
                {"negotiation_unanswered", r.negotiation_unanswered},
                {"load_average_before", load_before},
                {"load_average_after", load_now()},
                {"cpus", bench::online_cpus()}});
    return to_int(ExitCode::ok);
  }
  std::printf("row bench latency: %s, %zu negotiations and %zu raw round trips, %d background vehicles at 20 Hz\n",
              r.vendor.c_str(), neg.size(), raw.size(), r.background);
  std::printf("  %-12s %9s %9s %9s %9s %12s %12s  (us)\n", "", "p50", "p90", "p99", "max", "request p50",
              "response p50");
  std::printf("  %-12s %9.0f %9.0f %9.0f %9.0f %12.0f %12.0f\n", "raw", raw50, quantile(raw, 0.9), raw99, raw.back(),
              quantile(r.raw.request_leg_us, 0.5), quantile(r.raw.response_leg_us, 0.5));
  std::printf("  %-12s %9.0f %9.0f %9.0f %9.0f %12.0f %12.0f\n", "negotiation", n50, n90, n99, nmax,
              quantile(r.negotiation.request_leg_us, 0.5), quantile(r.negotiation.response_leg_us, 0.5));
  std::printf("  ratio p50 %.2f (goal <= 1.3), p99 %.2f (goal <= 2); unanswered: raw %d, negotiation %d\n", ratio50,
              ratio99, r.raw_unanswered, r.negotiation_unanswered);
  std::printf("  load average %.2f before, %.2f after, %d processors\n", load_before, load_now(), bench::online_cpus());
  return to_int(ExitCode::ok);
}

int scale(const bench::ScaleOptions& o, bool json, const std::atomic<bool>& stop) {
  const double load_before = load_now();
  PeerLauncher launcher;
  auto measured = bench::run_scale(o, launcher, stop);
  launcher.stop_all();
  if (auto* why = std::get_if<std::string>(&measured)) {
    std::fprintf(stderr, "row bench scale: %s\n", why->c_str());
    return to_int(ExitCode::run_failed);
  }
  const auto& r = std::get<bench::ScaleResult>(measured);
  const nlohmann::json discovery = r.discovery_s ? nlohmann::json(*r.discovery_s) : nlohmann::json(nullptr);
  if (json) {
    const char* criterion = r.segment_length_m > 0.0
                                ? "every vehicle holds a state of every vehicle within its own and "
                                  "adjacent segments"
                                : "every vehicle holds a state of every other";
    print_json({{"vendor", o.vendor},
                {"vehicles", r.vehicles},
                {"segment_length_m", r.segment_length_m},
                {"segments", r.segments},
                {"criterion", criterion},
                {"neighbours_mean", r.neighbours_mean},
                {"neighbours_min", r.neighbours_min},
                {"neighbours_max", r.neighbours_max},
                {"heard_all", r.heard_all},
                {"discovery_s", discovery},
                {"rss_mb_max", r.rss_mb_max},
                {"rss_mb_median", r.rss_mb_median},
                {"pss_mb_median", r.pss_mb_median},
                {"cpu_percent_host", r.cpu_percent_host},
                {"state_age_p99_ms", r.state_age_p99_ms},
                {"state_age_max_ms", r.state_age_max_ms},
                {"refused", r.refused},
                {"reports_missing", r.reports_missing},
                {"window_s", o.window_s},
                {"load_average_before", load_before},
                {"load_average_after", load_now()},
                {"cpus", bench::online_cpus()}});
    return r.discovery_s ? 0 : 4;
  }
  if (r.segment_length_m > 0.0) {
    std::printf(
        "row bench scale: %s, %d vehicle processes at 20 Hz on 3 lanes, road segments of %.0f m (%d), each "
        "reading its own and the adjacent segments\n",
        o.vendor.c_str(), r.vehicles, r.segment_length_m, r.segments);
    std::printf("  neighbours (vehicles within its own and adjacent segments): mean %.1f, min %d, max %d\n",
                r.neighbours_mean, r.neighbours_min, r.neighbours_max);
  } else {
    std::printf("row bench scale: %s, %d vehicle processes at 20 Hz, every one reading every other\n", o.vendor.c_str(),
                r.vehicles);
  }
  const char* whom = r.segment_length_m > 0.0 ? "its neighbours" : "all others";
  if (r.discovery_s) {
    std::printf("  discovery: every vehicle heard %s after %.2f s (goal <= 5 s)\n", whom, *r.discovery_s);
  } else {
    std::printf("  discovery: only %d of %d vehicles heard %s within %.0f s\n", r.heard_all, r.vehicles, whom,
                o.discovery_bound_s);
  }
  std::printf(
      "  resident memory per process: max %.1f MB, median %.1f MB (goal <= 12 MB); proportional (Pss) "
      "median %.1f MB\n",
      r.rss_mb_max, r.rss_mb_median, r.pss_mb_median);
  std::printf("  CPU, all vehicles, over %.0f s: %.1f %% of the host's %d processors (goal <= 60 %%)\n", o.window_s,
              r.cpu_percent_host, bench::online_cpus());
  std::printf(
      "  age of the newest neighbour state: p99 %.1f ms, max %.1f ms (goal p99 < 100 ms); refused %llu; "
      "reports missing %d of %d\n",
      r.state_age_p99_ms, r.state_age_max_ms, static_cast<unsigned long long>(r.refused), r.reports_missing,
      r.vehicles);
  std::printf("  load average %.2f before, %.2f after\n", load_before, load_now());
  return r.discovery_s ? 0 : 4;
}

struct LockstepOptions {
  std::string vendor = "cyclonedds";
  std::size_t vehicles = 10;
  double until_s = 60.0;
  int domain = 174;
};

int lockstep(const LockstepOptions& o, bool json, const std::atomic<bool>& stop) {
  const double load_before = load_now();
  PlanOptions options;
  options.vendor = o.vendor;
  options.vehicles = o.vehicles;
  options.until = o.until_s;
  options.domain = o.domain;
  // The vehicles read the same scenario file: the built-in one is written out for them, and removed after.
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("row-bench-lockstep-" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  options.scenario = (scratch / "default.textproto").string();
  std::ofstream(options.scenario) << scenario::default_scenario_text();
  const auto plan = options.load("row bench lockstep");
  if (!plan) {
    std::filesystem::remove_all(scratch);
    return to_int(ExitCode::usage);
  }
  FleetSettings settings;
  settings.vehicle_args = options.as_args();
  settings.self_exe = self_exe();
  settings.progress = false;
  bench::StepTimes times;
  const Time start = bench::monotonic_now();
  const FleetResult r =
      run_fleet(*plan, settings, stop, [&](fleet::Step k, const std::vector<Message>&) { times.on_step(k); });
  std::filesystem::remove_all(scratch);
  if (r.end != FleetResult::End::completed || !times.speedup(plan->step)) {
    std::fprintf(stderr, "row bench lockstep: the fleet did not complete: %s\n", r.why.c_str());
    return to_int(ExitCode::run_failed);
  }
  bench::LockstepResult out;
  out.vehicles = static_cast<int>(plan->vehicles.size());
  out.steps = times.stepped();
  out.simulated_s = to_seconds(plan->step * out.steps);
  out.stepping_wall_s = times.stepping_s();
  out.startup_wall_s = times.startup_s(start);
  out.total_wall_s = r.wall_s;
  out.speedup = *times.speedup(plan->step);
  const std::vector<double> intervals = times.intervals_ms();
  out.step_wall_p50_ms = bench::quantile(intervals, 0.5);
  out.step_wall_p90_ms = bench::quantile(intervals, 0.9);
  out.step_wall_max_ms = intervals.back();
  if (json) {
    print_json({{"vendor", o.vendor},
                {"vehicles", out.vehicles},
                {"speedup", out.speedup},
                {"steps", out.steps},
                {"simulated_s", out.simulated_s},
                {"stepping_wall_s", out.stepping_wall_s},
                {"startup_wall_s", out.startup_wall_s},
                {"total_wall_s", out.total_wall_s},
                {"step_wall_p50_ms", out.step_wall_p50_ms},
                {"step_wall_p90_ms", out.step_wall_p90_ms},
                {"step_wall_max_ms", out.step_wall_max_ms},
                {"load_average_before", load_before},
                {"load_average_after", load_now()},
                {"cpus", bench::online_cpus()}});
    return to_int(ExitCode::ok);
  }
  std::printf("row bench lockstep: %s, %d vehicle processes, %lld steps of %.3f s (%.1f s simulated)\n",
              o.vendor.c_str(), out.vehicles, static_cast<long long>(out.steps), to_seconds(plan->step),
              out.simulated_s);
  std::printf("  speedup %.1fx real time while stepping (goal >= 50): %.2f s wall for the steps\n", out.speedup,
              out.stepping_wall_s);
  std::printf("  wall time per step: p50 %.2f ms, p90 %.2f ms, max %.2f ms\n", out.step_wall_p50_ms,
              out.step_wall_p90_ms, out.step_wall_max_ms);
  std::printf("  start-up (processes, discovery, join) %.2f s; the whole run %.2f s wall\n", out.startup_wall_s,
              out.total_wall_s);
  std::printf("  load average %.2f before, %.2f after\n", load_before, load_now());
  return to_int(ExitCode::ok);
}

}  // namespace

void add_bench(CLI::App& app, Context& context) {
  CLI::App* cmd = app.add_subcommand("bench",
                                     "Benchmarks: negotiation latency vs raw DDS, fleet scale, lockstep "
                                     "speed (docs/performance.md)");
  cmd->require_subcommand(1);
  auto json = std::make_shared<bool>(false);

  auto lat = std::make_shared<bench::LatencyOptions>();
  CLI::App* l = cmd->add_subcommand("latency",
                                    "Negotiation round trip (two vehicle processes) against a raw "
                                    "ping-pong of the same vendor, under background vehicles");
  l->add_option("--vendor", lat->vendor, "cyclonedds or fastdds")->check(CLI::IsMember({"cyclonedds", "fastdds"}));
  l->add_option("--samples", lat->samples, "round trips of each kind")
      ->capture_default_str()
      ->transform(integer_in(1, 1000000));
  l->add_option("--background", lat->background, "vehicle processes publishing state at 20 Hz meanwhile")
      ->capture_default_str()
      ->transform(integer_in(0, 200));
  l->add_option("--domain", lat->domain, "DDS domain id of the negotiation; the raw pair uses the next one")
      ->capture_default_str()
      ->transform(integer_in(0, 231));
  l->add_option("--limit", lat->limit_s, "end the measurement after this many wall seconds")
      ->capture_default_str()
      ->check(duration_s());
  l->add_flag("--json", *json, "one JSON object instead of the table");
  l->callback([lat, json, &context] { context.exit_code = latency(*lat, *json, install_stop_handlers()); });

  auto sc = std::make_shared<bench::ScaleOptions>();
  CLI::App* s = cmd->add_subcommand("scale", "N vehicle processes at 20 Hz: discovery, memory, CPU, state age");
  s->add_option("--vendor", sc->vendor, "cyclonedds or fastdds")->check(CLI::IsMember({"cyclonedds", "fastdds"}));
  s->add_option("--vehicles", sc->vehicles, "vehicle processes")->capture_default_str()->transform(integer_in(2, 500));
  s->add_option("--domain", sc->domain, "DDS domain id")->capture_default_str()->transform(integer_in(0, 232));
  s->add_option("--window", sc->window_s, "measurement window after discovery, s")
      ->capture_default_str()
      ->check(duration_s());
  s->add_option("--discovery-bound", sc->discovery_bound_s, "longest wait for discovery, s")
      ->capture_default_str()
      ->check(duration_s());
  s->add_option("--segment-length", sc->segment_length_m,
                "road-segment partitions of vehicle_state, m (each vehicle reads its own and the adjacent segments; "
                "200 is a realistic choice); 0: off, every vehicle reads every other")
      ->capture_default_str()
      ->check(finite_in(0.0, 100000.0));
  s->add_flag("--json", *json, "one JSON object instead of the table");
  s->footer("Exit codes: 0 measured, 4 measured but not every vehicle heard every other, 3 failed, 2 bad options.");
  s->callback([sc, json, &context] { context.exit_code = scale(*sc, *json, install_stop_handlers()); });

  auto ls = std::make_shared<LockstepOptions>();
  CLI::App* k = cmd->add_subcommand("lockstep", "Simulated seconds per wall second of a lockstep fleet (row fleet)");
  k->add_option("--vendor", ls->vendor, "cyclonedds or fastdds")->check(CLI::IsMember({"cyclonedds", "fastdds"}));
  k->add_option("--vehicles", ls->vehicles, "vehicles of the built-in scene")
      ->capture_default_str()
      ->transform(integer_in(1, 200));
  k->add_option("--until", ls->until_s, "simulated seconds")->capture_default_str()->check(finite_in(1.0, 3600.0));
  k->add_option("--domain", ls->domain, "DDS domain id")->capture_default_str()->transform(integer_in(0, 232));
  k->add_flag("--json", *json, "one JSON object instead of the table");
  k->callback([ls, json, &context] { context.exit_code = lockstep(*ls, *json, install_stop_handlers()); });

  auto peer = std::make_shared<bench::PeerOptions>();
  CLI::App* p = cmd->add_subcommand("peer", "a child process of the benchmarks");
  p->group("");  // hidden: `row bench` starts these itself
  p->add_option("--role", peer->role, "state, responder or echo");
  p->add_option("--vendor", peer->vendor);
  p->add_option("--domain", peer->domain)->transform(integer_in(0, 232));
  p->add_option("--id", peer->id);
  p->add_option("--rate", peer->rate_hz)->check(finite_in(0.01, 1000.0));
  // The benchmarks give their peers their own bounds plus a margin: scale's discovery bound + window + 30 s.
  p->add_option("--limit", peer->limit_s)->check(duration_s(3 * max_bound_s));
  p->add_option("--position", peer->position_m)->check(finite_in(-1.0e7, 1.0e7));
  p->add_option("--neighbours", peer->neighbours)->transform(integer_in(0, 100000));
  p->add_option("--lane", peer->lane)->transform(integer_in(0, 3));
  p->add_option("--segment-length", peer->segment_length_m)->check(finite_in(0.0, 100000.0));
  p->add_option("--report", peer->report_path);
  p->callback([peer, &context] { context.exit_code = bench::run_peer(*peer, install_stop_handlers()); });
}

}  // namespace row::cli
