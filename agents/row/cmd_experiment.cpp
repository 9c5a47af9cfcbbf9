// row experiment: the experiments of Section 5 (Fig 9, Fig 10) and Section 6.3 (Table 2, and a transport-loss sweep)
// on every core, their CSV files and plots, the comparison with the paper, and any one trial as a scenario for
// `row fleet`.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <tuple>
#include <variant>

#include "children.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "row/experiment/calibration.hpp"
#include "row/experiment/failure.hpp"
#include "row/experiment/lane_change.hpp"
#include "row/experiment/plots.hpp"
#include "row/experiment/report.hpp"
#include "row/experiment/trial_scenario.hpp"
#include "row/io/input_file.hpp"
#include "row/io/output_file.hpp"

namespace row::cli {
namespace {

/// How long gnuplot may take to draw one figure.
constexpr std::chrono::milliseconds gnuplot_bound{120000};

namespace fs = std::filesystem;
namespace ex = row::experiment;

constexpr int exit_ok = to_int(ExitCode::ok);
constexpr int exit_failed = to_int(ExitCode::failed);  // a file could not be written, gnuplot failed, a trial collided
constexpr int exit_usage = to_int(ExitCode::usage);

/// The most values one list option (--flows, --budgets, --losses, ...) may hold: each is a point of the experiment,
/// so a range's count is bounded before any value is made (docs/experiments.md).
constexpr std::size_t max_list_points = 1000;

/// @return `text` as one finite number, or std::nullopt.
std::optional<double> number_of(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

/// "200:1600:100" (from:to:step, inclusive) or "600,1200".
/// @return the values, or a one-line reason: a component that is no finite number, a step that is not positive,
/// to < from, or more than max_list_points values.
std::variant<std::vector<double>, std::string> parse_list(const std::string& text) {
  std::vector<std::string> parts;
  const char separator = text.find(':') != std::string::npos ? ':' : ',';
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, separator);) parts.push_back(item);
  if (text.empty() || text.back() == separator) parts.push_back("");
  std::vector<double> values;
  for (const auto& item : parts) {
    const auto x = number_of(item);
    if (!x) return "'" + item.substr(0, 40) + "' is not a finite number";
    values.push_back(*x);
  }
  if (separator == ',') {
    if (values.size() > max_list_points) {
      return std::to_string(values.size()) + " values, more than " + std::to_string(max_list_points);
    }
    return values;
  }
  if (values.size() != 3) return std::string("a range is from:to:step");
  const double from = values[0], to = values[1], step = values[2];
  if (!(step > 0)) return std::string("the step of from:to:step must be positive");
  if (to < from) return std::string("from:to:step needs to >= from");
  const double count = std::floor((to - from) / step + 1e-9) + 1;  // finite: both are finite and step > 0
  if (!(count <= static_cast<double>(max_list_points))) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.4g points, more than %zu", count, max_list_points);
    return std::string(buf);
  }
  std::vector<double> out;
  for (int i = 0; i < static_cast<int>(count); ++i) out.push_back(from + i * step);
  return out;
}

/// @return the values of a list the caller checked already (empty when it is bad).
std::vector<double> values_of(const std::string& text) {
  auto parsed = parse_list(text);
  return std::holds_alternative<std::vector<double>>(parsed) ? std::get<std::vector<double>>(std::move(parsed))
                                                             : std::vector<double>{};
}

/// @return the values of option `name`, or std::nullopt after telling the user why not.
std::optional<std::vector<double>> list_option(const char* name, const std::string& text) {
  auto parsed = parse_list(text);
  if (auto* why = std::get_if<std::string>(&parsed)) {
    std::cerr << "row experiment: " << name << " " << text.substr(0, 80) << ": " << *why
              << " (from:to:step or a,b,c)\n";
    return std::nullopt;
  }
  return std::get<std::vector<double>>(std::move(parsed));
}

/// Writes one output file (a FIFO, a device or a directory in its place is refused, row::io::write_output).
bool write_file(const fs::path& path, const std::string& text) {
  const auto problem = io::write_output(path.string(), text);
  if (problem) std::cerr << "row experiment: cannot write " << path.string() << ": " << *problem << '\n';
  return !problem;
}

/// The largest CSV file `row experiment compare` reads back (row::io::read_input).
constexpr std::uint64_t max_csv_bytes = std::uint64_t{64} << 20;

/// @return the text of `path`, or std::nullopt when it is absent or refused (a FIFO, a device, over max_csv_bytes:
/// then said on stderr).
std::optional<std::string> read_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return std::nullopt;
  auto text = io::read_input(path.string(), max_csv_bytes);
  if (auto* e = std::get_if<io::InputError>(&text)) {
    std::cerr << "row experiment: " << path.string() << ": " << e->reason << '\n';
    return std::nullopt;
  }
  return std::get<std::string>(std::move(text));
}

/// Writes `name`.gp and runs it; @return true when `name`.png was drawn.
bool plot(const fs::path& dir, const std::string& name, const std::string& script) {
  const fs::path gp = dir / (name + ".gp");
  if (!write_file(gp, script)) return false;
  if (auto error = run_gnuplot(gp.string(), (dir / (name + ".gnuplot.log")).string(), gnuplot_bound)) {
    std::cerr << "row experiment: " << *error << '\n';
    return false;
  }
  std::printf("  %s\n", (dir / (name + ".png")).string().c_str());
  return true;
}

struct Options {
  std::size_t trials = 10000;
  std::uint64_t seed = 1;
  unsigned threads = 0;
  std::string out = "out/experiment";
  std::string flows = "200:1600:100";
  std::string fig10_flows = "600,1200";
  std::string budgets = "20:180:20";
  double cap_s = to_seconds(sim::MergeTrialSetup{}.time_cap);
  double drop_back_mps = ex::calibrated_drop_back_mps;  // the fit of row experiment calibrate
  double lateral_s = Params{}.lateral_duration_s;
  std::string losses = "0,0.05,0.2,0.5";  // failures: drop probabilities of the loss sweep
  double loss_flow = 1200.0;
  double loss_consent = 0.5;  // the new strategy's arm in the loss sweep
};

/// Writes comparison.md from the CSV files in `dir`. @return false when a file is missing or bad.
bool write_comparison(const fs::path& dir) {
  std::vector<ex::Fig9Row> fig9;
  std::vector<ex::Fig10Row> fig10;
  bool any = false;
  if (auto text = read_file(dir / "fig9.csv")) {
    auto parsed = ex::parse_fig9_csv(*text);
    if (auto* error = std::get_if<std::string>(&parsed)) {
      std::cerr << "row experiment: " << (dir / "fig9.csv").string() << ": " << *error << '\n';
      return false;
    }
    fig9 = std::get<0>(parsed);
    any = true;
  }
  if (auto text = read_file(dir / "fig10.csv")) {
    auto parsed = ex::parse_fig10_csv(*text);
    if (auto* error = std::get_if<std::string>(&parsed)) {
      std::cerr << "row experiment: " << (dir / "fig10.csv").string() << ": " << *error << '\n';
      return false;
    }
    fig10 = std::get<0>(parsed);
    any = true;
  }
  std::vector<ex::Table2Row> table2;
  if (auto text = read_file(dir / "table2.csv")) {
    auto parsed = ex::parse_table2_csv(*text);
    if (auto* error = std::get_if<std::string>(&parsed)) {
      std::cerr << "row experiment: " << (dir / "table2.csv").string() << ": " << *error << '\n';
      return false;
    }
    table2 = std::get<0>(parsed);
    any = true;
  }
  if (!any) {
    std::cerr << "row experiment: none of fig9.csv, fig10.csv, table2.csv in " << dir.string() << '\n';
    return false;
  }
  const std::string table = ex::comparison_markdown(fig9, fig10, table2);
  if (!write_file(dir / "comparison.md", table)) return false;
  std::printf("  %s\n\n%s", (dir / "comparison.md").string().c_str(), table.c_str());
  return true;
}

/// The base setup of every trial from the options. @return a message when the options are bad.
std::optional<std::string> base_params(const Options& o, Params& p) {
  p.drop_back_speed_delta_mps = o.drop_back_mps;
  p.lateral_duration_s = o.lateral_s;
  return validate(p);
}

bool make_out_dir(const Options& o) {
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) std::cerr << "row experiment: cannot create " << o.out << ": " << ec.message() << '\n';
  return !ec;
}

double since(std::chrono::steady_clock::time_point started) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

/// The runner's options for `o`: `workers` threads, the base seed, progress reported to `progress`.
ex::RunnerOptions runner_options(const Options& o, unsigned workers, ex::StderrProgress& progress) {
  ex::RunnerOptions options;
  options.threads = workers;
  options.base_seed = o.seed;
  options.progress = &progress;
  return options;
}

/// Table 2 (Section 6.3): DIR/table2.csv and a table on stdout. @return false when the file could not be written.
bool run_table2(const Options& o) {
  sim::FailureTrialSetup base;
  base.time_cap = from_seconds(o.cap_s);
  if (base_params(o, base.params)) return false;  // checked by the caller
  const auto points = ex::table2_points();
  const unsigned workers = ex::worker_count(o.threads);
  std::printf(
      "row experiment table2: %zu points x %zu trials, seed %llu, %u threads, trial cap %g s, drop-back %g m/s; "
      "f2 speed U[10, 25] m/s, acceleration start U[0, 4] s after the move starts, acceleration U[0, 2] m/s^2 up "
      "to 30 m/s; target lane: human-like responders, consent probability 1 (silent)\n",
      points.size(), o.trials, static_cast<unsigned long long>(o.seed), workers, o.cap_s, o.drop_back_mps);
  std::fflush(stdout);
  ex::StderrProgress progress("row experiment table2", [&](std::size_t i) {
    return std::string(points[i].strategy == StrategyKind::rss ? "rss" : "new") + " at " +
           std::to_string(static_cast<int>(points[i].flow_veh_h)) + " veh/h";
  });
  const ex::RunnerOptions options = runner_options(o, workers, progress);
  const auto started = std::chrono::steady_clock::now();
  const auto results = ex::run_failures(base, points, o.trials, options);
  const double wall = since(started);
  const auto rows = ex::table2_rows(results);
  const fs::path dir(o.out);
  bool ok = write_file(dir / "table2.csv", ex::to_csv(rows));
  std::printf(
      "ran %zu failure trials in %.1f s wall\n\nTable 2 (shares of the trials that merged; no_merge: the "
      "ego never started a move within the cap, not in the shares)\n%s\nwrote:\n  %s\n",
      results.outcomes.size(), wall, ex::table2_text(rows).c_str(), (dir / "table2.csv").string().c_str());
  ok = plot(dir, "table2", ex::table2_plot_script(rows, (dir / "table2.png").string())) && ok;
  return ok;
}

/// The transport-loss sweep: DIR/loss.csv and a table on stdout.
bool run_loss_sweep(const Options& o) {
  sim::MergeTrialSetup base;
  base.time_cap = from_seconds(o.cap_s);
  if (base_params(o, base.params)) return false;
  const std::vector<double> losses = values_of(o.losses);  // checked by run_failure_experiments
  const std::vector<ex::StrategyArm> arms{{StrategyKind::new_strategy, o.loss_consent}, {StrategyKind::rss, 0.0}};
  const auto points = ex::loss_grid(arms, losses, o.loss_flow);
  const unsigned workers = ex::worker_count(o.threads);
  std::printf(
      "row experiment loss: %zu points x %zu trials at %g veh/h (new p=%g, rss), drop on every topic of "
      "every receiver, seed %llu, %u threads, trial cap %g s, drop-back %g m/s\n",
      points.size(), o.trials, o.loss_flow, o.loss_consent, static_cast<unsigned long long>(o.seed), workers, o.cap_s,
      o.drop_back_mps);
  std::fflush(stdout);
  ex::StderrProgress progress("row experiment loss", [&](std::size_t i) {
    return ex::label(points[i].arm) + " loss " + std::to_string(static_cast<int>(std::lround(100 * points[i].loss))) +
           " %";
  });
  const ex::RunnerOptions options = runner_options(o, workers, progress);
  const auto started = std::chrono::steady_clock::now();
  const auto results = ex::run_loss(base, points, o.trials, options);
  const double wall = since(started);
  const auto rows = ex::loss_rows(results);
  const fs::path dir(o.out);
  const bool ok = write_file(dir / "loss.csv", ex::to_csv(rows));
  std::printf(
      "ran %zu lossy trials in %.1f s wall\n\nTransport loss at %g veh/h (new strategy p = %g)\n%s\n"
      "wrote:\n  %s\n",
      results.outcomes.size(), wall, o.loss_flow, o.loss_consent, ex::loss_text(rows).c_str(),
      (dir / "loss.csv").string().c_str());
  return ok;
}

/// `table2` alone, or `failures` (table2 and the loss sweep); then comparison.md from what DIR holds.
int run_failure_experiments(const Options& o, bool loss) {
  Params p;
  if (auto bad = base_params(o, p)) {
    std::cerr << "row experiment: " << *bad << '\n';
    return exit_usage;
  }
  std::vector<double> losses;
  if (loss) {
    auto parsed = list_option("--losses", o.losses);
    if (!parsed) return exit_usage;
    losses = std::move(*parsed);
  }
  if (loss &&
      (losses.empty() || std::any_of(losses.begin(), losses.end(), [](double l) { return !(l >= 0 && l <= 1); }))) {
    std::cerr << "row experiment: --losses takes drop probabilities in [0, 1]: a,b,c or from:to:step\n";
    return exit_usage;
  }
  if (!(o.loss_flow >= 50.0 && o.loss_flow <= 3000.0)) {
    std::cerr << "row experiment: --loss-flow must lie in [50, 3000] veh/h\n";
    return exit_usage;
  }
  if (!make_out_dir(o)) return exit_failed;
  bool ok = run_table2(o);
  if (loss) ok = run_loss_sweep(o) && ok;
  ok = write_comparison(fs::path(o.out)) && ok;
  return ok ? exit_ok : exit_failed;
}

/// The lists of a Fig 9 / Fig 10 run: --flows, --fig10-flows and --budgets, each parsed when the run uses it.
struct RunLists {
  std::vector<double> flows9, flows10, budgets;
};

/// @return the lists, every flow in [50, 3000] veh/h and every budget in [0, --cap]; std::nullopt after saying in one
/// line on stderr what is refused.
std::optional<RunLists> run_lists(const Options& o, bool fig9, bool fig10) {
  RunLists l;
  for (auto [name, text, values, wanted] : {std::tuple{"--flows", &o.flows, &l.flows9, fig9},
                                            std::tuple{"--fig10-flows", &o.fig10_flows, &l.flows10, fig10},
                                            std::tuple{"--budgets", &o.budgets, &l.budgets, fig10}}) {
    if (!wanted) continue;
    auto parsed = list_option(name, *text);
    if (!parsed) return std::nullopt;
    *values = std::move(*parsed);
  }
  for (const auto* list : {&l.flows9, &l.flows10}) {  // --flows and --fig10-flows alike
    for (const double f : *list) {
      if (!(f >= 50.0 && f <= 3000.0)) {
        std::cerr << "row experiment: flows must lie in [50, 3000] veh/h\n";
        return std::nullopt;
      }
    }
  }
  for (const double b : l.budgets) {  // every budget, not only the last: a list need not be sorted
    if (b > o.cap_s) {
      std::cerr << "row experiment: a budget exceeds the trial cap (--cap " << o.cap_s << " s)\n";
      return std::nullopt;
    }
    if (!(b >= 0.0)) {
      std::cerr << "row experiment: --budgets: a budget must be >= 0 s, not " << b << "\n";
      return std::nullopt;
    }
  }
  return l;
}

int run_experiments(const Options& o, bool fig9, bool fig10, bool table2 = false) {
  const auto lists = run_lists(o, fig9, fig10);
  if (!lists) return exit_usage;
  const auto& [flows9, flows10, budgets] = *lists;
  sim::MergeTrialSetup base;
  base.time_cap = from_seconds(o.cap_s);
  base.params.drop_back_speed_delta_mps = o.drop_back_mps;
  base.params.lateral_duration_s = o.lateral_s;
  if (auto bad = validate(base.params)) {
    std::cerr << "row experiment: " << *bad << '\n';
    return exit_usage;
  }
  // One set of trials for both figures: a point both use is run once (the same seeds either way).
  std::vector<double> flows = fig9 ? flows9 : std::vector<double>{};
  if (fig10) {
    for (const double f : flows10) {
      if (std::find(flows.begin(), flows.end(), f) == flows.end()) flows.push_back(f);
    }
  }
  const auto arms = ex::paper_arms();
  const auto points = ex::grid(arms, flows);
  if (!make_out_dir(o)) return exit_failed;
  const unsigned workers = ex::worker_count(o.threads);
  std::printf(
      "row experiment: %zu points x %zu trials, seed %llu, %u threads, trial cap %g s, drop-back %g m/s, "
      "lateral move %g s\n",
      points.size(), o.trials, static_cast<unsigned long long>(o.seed), workers, o.cap_s, o.drop_back_mps, o.lateral_s);
  std::fflush(stdout);
  ex::StderrProgress progress("row experiment", [&](std::size_t i) {
    return ex::label(points[i].arm) + " at " + std::to_string(static_cast<int>(points[i].flow_veh_h)) + " veh/h";
  });
  const ex::RunnerOptions options = runner_options(o, workers, progress);
  const auto started = std::chrono::steady_clock::now();
  const ex::LaneChangeResults results = ex::run_lane_change(base, points, o.trials, options);
  const double wall = since(started);
  std::size_t collisions = 0;
  for (const auto& t : results.outcomes) collisions += t.collided ? 1 : 0;
  std::printf("ran %zu trials in %.1f s wall (%.2f ms a trial on %u threads); %zu collisions\nwrote:\n",
              results.outcomes.size(), wall,
              1000.0 * wall * workers / static_cast<double>(std::max<std::size_t>(1, results.outcomes.size())), workers,
              collisions);

  const fs::path dir(o.out);
  bool ok = true;
  if (fig9) {
    const auto rows = ex::fig9_rows(results, arms, flows9);
    ok = write_file(dir / "fig9.csv", ex::to_csv(rows)) && ok;
    std::printf("  %s\n", (dir / "fig9.csv").string().c_str());
    ok = plot(dir, "fig9", ex::fig9_plot_script(rows, (dir / "fig9.png").string())) && ok;
  }
  if (fig10) {
    const auto rows = ex::fig10_rows(results, arms, flows10, budgets);
    ok = write_file(dir / "fig10.csv", ex::to_csv(rows)) && ok;
    std::printf("  %s\n", (dir / "fig10.csv").string().c_str());
    ok = plot(dir, "fig10", ex::fig10_plot_script(rows, (dir / "fig10.png").string())) && ok;
  }
  if (table2) ok = run_table2(o) && ok;  // its collisions are State 3, an outcome, not a failure of the run
  ok = write_comparison(dir) && ok;
  if (collisions > 0) std::fprintf(stderr, "row experiment: %zu trials ended in a collision\n", collisions);
  return ok && collisions == 0 ? exit_ok : exit_failed;
}

struct TrialOptions {
  std::string strategy = "new";
  double consent = 0.5;
  double flow = 1200.0;
  std::uint64_t seed = 1;
  std::uint64_t index = 0;
  double cap_s = to_seconds(sim::MergeTrialSetup{}.time_cap);
  double drop_back_mps = ex::calibrated_drop_back_mps;  // as the experiments run their trials
};

/// The options of the single-trial commands; `with_consent` false for failure-trial, whose target lane is always
/// human-like at consent probability 1 (as Table 2 runs it), so that it refuses a --consent it would ignore.
void add_trial_options(CLI::App& cmd, TrialOptions& t, bool with_consent = true) {
  cmd.add_option("--strategy", t.strategy, "new or rss")->check(CLI::IsMember({"new", "rss"}))->capture_default_str();
  if (with_consent) {
    cmd.add_option("--consent", t.consent, "consent probability of the target lane (new strategy)")
        ->check(finite_in(0.0, 1.0))
        ->capture_default_str();
  }
  cmd.add_option("--flow", t.flow, "target-lane flow, veh/h")->check(finite_in(50.0, 3000.0))->capture_default_str();
  cmd.add_option("--seed", t.seed, "the experiment's seed (as row experiment --seed)")
      ->capture_default_str()
      ->transform(unsigned_decimal());
  cmd.add_option("--index", t.index, "the trial's index within its point (0-based)")
      ->capture_default_str()
      ->transform(unsigned_decimal());
  cmd.add_option("--cap", t.cap_s, "trial time cap, s")->check(finite_in(1.0, 3600.0))->capture_default_str();
  cmd.add_option("--drop-back", t.drop_back_mps,
                 "Params::drop_back_speed_delta_mps, m/s (as row experiment --drop-back)")
      ->capture_default_str()
      ->check(finite_in(0.0, 29.0));
}

/// The setup and seed of trial `index` of the point (strategy, consent, flow), exactly as the experiments run it.
std::pair<sim::MergeTrialSetup, std::uint64_t> trial_of(const TrialOptions& t) {
  ex::LaneChangePoint point;
  point.arm.strategy = t.strategy == "rss" ? StrategyKind::rss : StrategyKind::new_strategy;
  point.arm.consent_probability = t.strategy == "rss" ? 0.0 : t.consent;
  point.flow_veh_h = t.flow;
  sim::MergeTrialSetup base;
  base.time_cap = from_seconds(t.cap_s);
  base.params.drop_back_speed_delta_mps = t.drop_back_mps;
  return {ex::trial_setup(base, point), ex::lane_change_trial_seed(t.seed, point, t.index)};
}

void add_run_options(CLI::App& cmd, Options& o, bool fig9, bool fig10, bool loss = false) {
  cmd.add_option("--trials", o.trials, "trials per point")->transform(integer_in(1, 1000000))->capture_default_str();
  cmd.add_option("--seed", o.seed, "base seed; trial k of a point has seed SplitMix64(seed, point, k)")
      ->capture_default_str()
      ->transform(unsigned_decimal());
  cmd.add_option("--threads", o.threads, "worker threads (0: every core); the output does not depend on it")
      ->capture_default_str()
      ->transform(integer_in(0, 1024));
  cmd.add_option("--out", o.out, "directory for the CSV files, plots and comparison.md")->capture_default_str();
  if (fig9) {
    cmd.add_option("--flows", o.flows, "Fig 9 flows, veh/h: from:to:step or a,b,c")->capture_default_str();
  }
  if (fig10) {
    cmd.add_option("--fig10-flows", o.fig10_flows, "Fig 10 flows (one panel each), veh/h")->capture_default_str();
    cmd.add_option("--budgets", o.budgets, "Fig 10 time budgets, s: from:to:step or a,b,c")->capture_default_str();
  }
  cmd.add_option("--cap", o.cap_s, "trial time cap, s: a lane change not done by then counts at the cap")
      ->check(finite_in(1.0, 3600.0))
      ->capture_default_str();
  cmd.add_option("--drop-back", o.drop_back_mps,
                 "Params::drop_back_speed_delta_mps, m/s (how fast the ego moves from gap to gap; the default is the "
                 "calibrated value, 3 reproduces the uncalibrated runs)")
      ->capture_default_str()
      ->check(finite_in(0.0, 100.0));
  cmd.add_option("--lateral", o.lateral_s, "sensitivity: Params::lateral_duration_s, s")
      ->capture_default_str()
      ->check(duration_s(60.0));
  if (loss) {
    cmd.add_option("--losses", o.losses, "loss sweep: drop probabilities on every topic, a,b,c")->capture_default_str();
    cmd.add_option("--loss-flow", o.loss_flow, "loss sweep: target-lane flow, veh/h")
        ->capture_default_str()
        ->check(finite_in(50.0, 3000.0));
    cmd.add_option("--loss-consent", o.loss_consent, "loss sweep: consent probability of the new strategy's arm")
        ->check(finite_in(0.0, 1.0))
        ->capture_default_str();
  }
}

/// One figure of `row experiment plot`: DIR/NAME.csv parsed by `parse` and drawn by `script`; a file that does not
/// parse is refused in one line. @return false when the file is there and could not be drawn; sets `any` when it is.
template <class Parse, class Script>
bool replot(const fs::path& dir, const std::string& name, Parse parse, Script script, bool& any) {
  const auto text = read_file(dir / (name + ".csv"));
  if (!text) return true;
  any = true;
  auto parsed = parse(*text);
  if (const auto* problem = std::get_if<std::string>(&parsed)) {
    std::cerr << "row experiment: " << (dir / (name + ".csv")).string() << ": " << *problem << '\n';
    return false;
  }
  return plot(dir, name, script(std::get<0>(parsed), (dir / (name + ".png")).string()));
}

/// `row experiment plot`: fig9.png, fig10.png and table2.png drawn again from the CSV files in `in`. @return the exit
/// code.
int replot_figures(const std::string& in) {
  const fs::path dir(in);
  bool any = false;
  bool ok = replot(dir, "fig9", ex::parse_fig9_csv, ex::fig9_plot_script, any);
  ok = replot(dir, "fig10", ex::parse_fig10_csv, ex::fig10_plot_script, any) && ok;
  ok = replot(dir, "table2", ex::parse_table2_csv, ex::table2_plot_script, any) && ok;
  if (!any) std::cerr << "row experiment: none of fig9.csv, fig10.csv, table2.csv in " << dir.string() << '\n';
  return ok && any ? exit_ok : exit_failed;
}

/// `row experiment failure-trial`: one Table 2 trial in-process, its draws and its outcome on one line.
void print_failure_trial(const TrialOptions& options) {
  const ex::FailurePoint point{options.strategy == "rss" ? StrategyKind::rss : StrategyKind::new_strategy,
                               options.flow};
  sim::FailureTrialSetup base;
  base.time_cap = from_seconds(options.cap_s);
  base.params.drop_back_speed_delta_mps = options.drop_back_mps;
  const std::uint64_t seed = ex::trial_seed(options.seed, ex::failure_point_key(point), options.index);
  const auto setup = ex::failure_setup(base, point, seed);
  const auto r = sim::run_failure_trial(setup, seed);
  std::printf(
      "failure trial %llu seed %llu: f2 %.2f m/s, accelerates %.2f s after the move at %.2f m/s^2: "
      "%s (State %d) at %.1f s, move started at %.1f s, returns %u, elude %.2f s, return needed %.2f s",
      static_cast<unsigned long long>(options.index), static_cast<unsigned long long>(seed), setup.f2_speed_mps,
      setup.accel_start_s, setup.accel_mps2, sim::to_string(r.state), static_cast<int>(r.state), r.time_cost_s,
      r.stats.started_at ? to_seconds(*r.stats.started_at) : -1.0, r.stats.returns, r.stats.elude_time_s.value_or(-1.0),
      r.stats.return_time_needed_s.value_or(-1.0));
  for (const auto& c : r.collisions) std::printf("; collision: %s hit %s", c.rear.c_str(), c.front.c_str());
  std::printf("\n");
}

/// `row experiment trial`: one trial of a point in-process, its outcome on one line. @return the exit code.
int print_trial(const TrialOptions& options) {
  const auto [setup, seed] = trial_of(options);
  const auto r = sim::run_merge_trial(setup, seed);
  const char* outcome = !r.collisions.empty() ? "collision" : (r.completed ? "completed" : "capped");
  std::printf("trial %llu seed %llu: %s time_s %.1f requests %u consented %u rejected %u returns %u vehicles %zu\n",
              static_cast<unsigned long long>(options.index), static_cast<unsigned long long>(seed), outcome,
              r.time_cost_s, r.stats.requests_sent, r.stats.consented, r.stats.rejected, r.stats.returns, r.vehicles);
  return r.collisions.empty() ? exit_ok : exit_failed;
}

}  // namespace

void add_experiment(CLI::App& app, Context& context) {
  CLI::App* cmd = app.add_subcommand(
      "experiment", "The experiments of Section 5 and 6.3: Fig 9, Fig 10, Table 2, compared with the paper");
  cmd->require_subcommand(1);
  cmd->footer("Exit codes: 0 done, 1 a file or plot could not be written or a trial collided, 2 bad options.");

  struct Runs {
    Options fig9, fig10, all, table2, failures;
  };
  auto runs = std::make_shared<Runs>();
  CLI::App* fig9 = cmd->add_subcommand("fig9", "Mean time cost of a lane change against flow: fig9.csv, fig9.png");
  add_run_options(*fig9, runs->fig9, true, false);
  fig9->callback([runs, &context] { context.exit_code = run_experiments(runs->fig9, true, false); });
  CLI::App* fig10 = cmd->add_subcommand("fig10", "Success rate within a time budget: fig10.csv, fig10.png");
  add_run_options(*fig10, runs->fig10, false, true);
  fig10->callback([runs, &context] { context.exit_code = run_experiments(runs->fig10, false, true); });
  CLI::App* all = cmd->add_subcommand("all", "Fig 9 and Fig 10 from one set of trials, Table 2, and comparison.md");
  add_run_options(*all, runs->all, true, true);
  all->callback([runs, &context] { context.exit_code = run_experiments(runs->all, true, true, true); });
  CLI::App* table2 = cmd->add_subcommand(
      "table2", "Table 2 (Section 6.3): f2 accelerates after acquiescing; shares of States 1-3: table2.csv");
  add_run_options(*table2, runs->table2, false, false);
  table2->callback([runs, &context] { context.exit_code = run_failure_experiments(runs->table2, false); });
  CLI::App* failures = cmd->add_subcommand(
      "failures", "Table 2, and the Section 5 lane change under transport loss 0-50 %: table2.csv, loss.csv");
  add_run_options(*failures, runs->failures, false, false, true);
  failures->callback([runs, &context] { context.exit_code = run_failure_experiments(runs->failures, true); });

  add_calibrate(*cmd, context);

  auto in = std::make_shared<std::string>("out/experiment");
  CLI::App* compare = cmd->add_subcommand(
      "compare", "The paper's claims beside the numbers in DIR/fig9.csv, fig10.csv, table2.csv: DIR/comparison.md");
  compare->add_option("--in", *in, "directory of row experiment's CSV files")->capture_default_str();
  compare->callback([in, &context] {
    std::printf("wrote:\n");
    context.exit_code = write_comparison(*in) ? exit_ok : exit_failed;
  });

  auto plot_in = std::make_shared<std::string>("out/experiment");
  CLI::App* replot =
      cmd->add_subcommand("plot", "Draw DIR/fig9.png, fig10.png and table2.png again from the CSV files in DIR");
  replot->add_option("--in", *plot_in, "directory of row experiment's CSV files")->capture_default_str();
  replot->callback([plot_in, &context] { context.exit_code = replot_figures(*plot_in); });

  auto scenario = std::make_shared<TrialOptions>();
  CLI::App* ts = cmd->add_subcommand(
      "trial-scenario", "Print trial INDEX of a point as a scenario file: `row fleet` runs exactly that trial");
  add_trial_options(*ts, *scenario);
  ts->callback([scenario] {
    const auto [setup, seed] = trial_of(*scenario);
    char name[96];
    std::snprintf(name, sizeof name, "trial-%s-p%g-%g-%llu", scenario->strategy.c_str(), setup.consent_probability,
                  setup.flow_veh_h, static_cast<unsigned long long>(scenario->index));
    std::cout << ex::trial_scenario_text(setup, seed, name);
  });

  auto failure = std::make_shared<TrialOptions>();
  CLI::App* ft = cmd->add_subcommand(
      "failure-trial", "Run Table 2 trial INDEX of (strategy, flow) in-process and print its draws and outcome");
  add_trial_options(*ft, *failure, false);
  ft->callback([failure] { print_failure_trial(*failure); });

  auto one = std::make_shared<TrialOptions>();
  CLI::App* trial = cmd->add_subcommand("trial", "Run trial INDEX of a point in-process and print its outcome");
  add_trial_options(*trial, *one);
  trial->callback([one, &context] { context.exit_code = print_trial(*one); });
}

}  // namespace row::cli
