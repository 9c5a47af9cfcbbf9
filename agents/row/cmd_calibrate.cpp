// row experiment calibrate: fits the search speed (Params::drop_back_speed_delta_mps) so that the RSS mean time cost
// is the paper's 2 min at 1160 veh/h (Section 5, Fig 9), by bisection on the same trials for every value; prints
// every value tried, the fit and its interval, and writes DIR/calibration.csv (docs/experiments.md, "Calibration").

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "row/experiment/calibration.hpp"
#include "row/io/output_file.hpp"

namespace row::cli {
namespace {

namespace ex = row::experiment;
namespace fs = std::filesystem;

struct CalibrateOptions {
  ex::CalibrationSpec spec;
  std::uint64_t seed = 1;
  unsigned threads = 0;
  double cap_s = to_seconds(sim::MergeTrialSetup{}.time_cap);
  double lateral_s = Params{}.lateral_duration_s;
  std::string out = "out/experiment";
};

void print_evaluation(const ex::CalibrationEvaluation& e) {
  std::printf("  drop-back %7.4f m/s: mean %6.1f s +- %4.1f s (95 %%), %5.1f %% capped\n", e.drop_back_mps,
              e.time.mean_s, e.time.ci95_s, 100.0 * e.time.capped_share);
  std::fflush(stdout);
}

/// @return the search speed `x` as text, or `beyond` for an interval end that the bracket does not reach.
std::string bound_text(const std::optional<double>& x, const char* beyond) {
  if (!x) return beyond;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", *x);
  return buf;
}

bool write_csv(const fs::path& dir, const ex::CalibrationResult& r) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const auto problem = io::write_output((dir / "calibration.csv").string(), ex::to_csv(r));
  if (ec || problem) {
    std::cerr << "row experiment calibrate: cannot write " << (dir / "calibration.csv").string() << ": "
              << (problem ? *problem : ec.message()) << '\n';
    return false;
  }
  std::printf("wrote:\n  %s\n", (dir / "calibration.csv").string().c_str());
  return true;
}

int run_calibration(const CalibrateOptions& o) {
  const ex::CalibrationSpec& s = o.spec;
  sim::MergeTrialSetup base;
  base.time_cap = from_seconds(o.cap_s);
  base.params.lateral_duration_s = o.lateral_s;
  for (const double x : {s.lo_mps, s.hi_mps}) {
    if (auto bad = validate(ex::calibration_setup(base, s.anchor, x).params)) {
      std::cerr << "row experiment calibrate: " << *bad << '\n';
      return to_int(ExitCode::usage);
    }
  }
  if (!(s.lo_mps < s.hi_mps)) {
    std::cerr << "row experiment calibrate: --lo must be below --hi\n";
    return to_int(ExitCode::usage);
  }
  ex::RunnerOptions options;
  options.threads = ex::worker_count(o.threads);
  options.base_seed = o.seed;
  std::printf(
      "row experiment calibrate: RSS mean time cost %g s at %g veh/h, search speed in [%g, %g] m/s to %g m/s, "
      "%zu trials a value (the same seeds for every value), seed %llu, %u threads, trial cap %g s\n",
      s.anchor.mean_time_s, s.anchor.flow_veh_h, s.lo_mps, s.hi_mps, s.tolerance_mps, s.trials,
      static_cast<unsigned long long>(o.seed), options.threads, o.cap_s);
  const ex::CalibrationResult r = ex::calibrate(base, s, options, print_evaluation);
  const bool written = write_csv(o.out, r);
  if (!r.fit_mps) {
    std::printf("no fit: the mean time cost at %g m/s and at %g m/s does not bracket %g s\n", s.lo_mps, s.hi_mps,
                s.anchor.mean_time_s);
    return to_int(ExitCode::failed);
  }
  std::printf(
      "fit: drop-back %.2f m/s (mean there %.1f s +- %.1f s); 95 %% interval [%s, %s] m/s: the search speeds whose "
      "mean lies within %.1f s +- %.1f s; %zu values run\n",
      *r.fit_mps, r.at_fit.mean_s, r.at_fit.ci95_s, bound_text(r.interval_lo_mps, "below the bracket").c_str(),
      bound_text(r.interval_hi_mps, "above the bracket").c_str(), s.anchor.mean_time_s, r.at_fit.ci95_s,
      r.evaluations.size());
  return written ? to_int(ExitCode::ok) : to_int(ExitCode::failed);
}

}  // namespace

void add_calibrate(CLI::App& experiment, Context& context) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = experiment.add_subcommand(
      "calibrate", "Fit --drop-back so that the RSS mean time cost is 120 s at 1160 veh/h (Fig 9's anchor)");
  cmd->footer(
      "Exit codes: 0 fitted, 1 the bracket does not hold the target or a file could not be written, 2 bad "
      "options.");
  ex::CalibrationSpec& s = o->spec;
  cmd->add_option("--trials", s.trials, "trials per value")->transform(integer_in(10, 1000000))->capture_default_str();
  cmd->add_option("--seed", o->seed, "base seed (as row experiment --seed)")
      ->capture_default_str()
      ->transform(unsigned_decimal());
  cmd->add_option("--threads", o->threads, "worker threads (0: every core); the output does not depend on it")
      ->capture_default_str()
      ->transform(integer_in(0, 1024));
  cmd->add_option("--flow", s.anchor.flow_veh_h, "the anchor's flow, veh/h")
      ->check(finite_in(50.0, 3000.0))
      ->capture_default_str();
  cmd->add_option("--target", s.anchor.mean_time_s, "the anchor's RSS mean time cost, s")
      ->check(finite_in(1.0, 3600.0))
      ->capture_default_str();
  cmd->add_option("--lo", s.lo_mps, "lower end of the search speed's bracket, m/s")
      ->check(finite_in(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--hi", s.hi_mps, "upper end of the bracket, m/s")
      ->check(finite_in(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--tolerance", s.tolerance_mps, "width at which each bisection stops, m/s")
      ->check(finite_in(1e-4, 10.0))
      ->capture_default_str();
  cmd->add_option("--cap", o->cap_s, "trial time cap, s")->check(finite_in(1.0, 3600.0))->capture_default_str();
  cmd->add_option("--lateral", o->lateral_s, "Params::lateral_duration_s, s")
      ->check(duration_s(60.0))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "directory for calibration.csv")->capture_default_str();
  cmd->callback([o, &context] { context.exit_code = run_calibration(*o); });
}

}  // namespace row::cli
