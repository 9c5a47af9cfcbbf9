#include "row/experiment/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace row::experiment {

std::optional<Crossing> bisect_decreasing(const std::function<double(double)>& f, double lo, double hi, double target,
                                          double tolerance, const std::vector<std::pair<double, double>>& known) {
  const bool finite = std::isfinite(lo) && std::isfinite(hi) && std::isfinite(target) && std::isfinite(tolerance);
  if (!finite || !(lo < hi) || !(tolerance > 0.0)) return std::nullopt;
  if (!(f(lo) > target && f(hi) <= target)) return std::nullopt;
  Crossing c{lo, hi};
  for (const auto& [x, y] : known) {
    if (x > c.lo && x < hi && y > target) c.lo = x;  // the largest value known above the target
  }
  for (const auto& [x, y] : known) {
    if (x > c.lo && x < c.hi && y <= target) c.hi = x;  // the smallest one above that known at or below it
  }
  while (c.hi - c.lo > tolerance) {
    const double m = c.mid();
    if (m <= c.lo || m >= c.hi) break;  // the bracket is as narrow as doubles go
    (f(m) > target ? c.lo : c.hi) = m;
  }
  return c;
}

sim::MergeTrialSetup calibration_setup(const sim::MergeTrialSetup& base, const CalibrationAnchor& anchor,
                                       double drop_back_mps) {
  sim::MergeTrialSetup s = base;
  s.params.drop_back_speed_delta_mps = drop_back_mps;
  return trial_setup(s, {anchor.arm, anchor.flow_veh_h});
}

CalibrationResult calibrate(const sim::MergeTrialSetup& base, const CalibrationSpec& spec, RunnerOptions options,
                            const std::function<void(const CalibrationEvaluation&)>& on_evaluation) {
  CalibrationResult r;
  options.point_keys = {point_key({spec.anchor.arm, spec.anchor.flow_veh_h})};
  std::map<double, TimeSummary> memo;
  const std::function<double(double)> mean_at = [&](double x) {
    if (auto it = memo.find(x); it != memo.end()) return it->second.mean_s;
    const sim::MergeTrialSetup setup = calibration_setup(base, spec.anchor, x);
    const auto outcomes = run_trials<TrialOutcome>(
        1, spec.trials, options,
        [&](std::size_t, std::size_t, std::uint64_t seed) { return outcome_of(sim::run_merge_trial(setup, seed)); });
    const CalibrationEvaluation e{x, summarize_time(outcomes)};
    memo.emplace(x, e.time);
    r.evaluations.push_back(e);
    if (on_evaluation) on_evaluation(e);
    return e.time.mean_s;
  };
  const auto known = [&] {
    std::vector<std::pair<double, double>> k;
    for (const auto& [x, s] : memo) k.emplace_back(x, s.mean_s);
    return k;
  };
  const double target = spec.anchor.mean_time_s;
  const auto fit = bisect_decreasing(mean_at, spec.lo_mps, spec.hi_mps, target, spec.tolerance_mps);
  if (!fit) return r;
  r.fit_mps = fit->mid();
  mean_at(*r.fit_mps);
  r.at_fit = memo.at(*r.fit_mps);
  const double h = r.at_fit.ci95_s;
  if (auto a = bisect_decreasing(mean_at, spec.lo_mps, spec.hi_mps, target + h, spec.tolerance_mps, known())) {
    r.interval_lo_mps = a->mid();
  }
  if (auto b = bisect_decreasing(mean_at, spec.lo_mps, spec.hi_mps, target - h, spec.tolerance_mps, known())) {
    r.interval_hi_mps = b->mid();
  }
  return r;
}

std::string to_csv(const CalibrationResult& result) {
  std::vector<CalibrationEvaluation> rows = result.evaluations;
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.drop_back_mps < b.drop_back_mps; });
  std::string out = "drop_back_mps,mean_s,ci95_s,capped_share,trials\n";
  for (const auto& e : rows) {
    char line[160];
    std::snprintf(line, sizeof line, "%.6g,%.3f,%.3f,%.4f,%zu\n", e.drop_back_mps, e.time.mean_s, e.time.ci95_s,
                  e.time.capped_share, e.time.trials);
    out += line;
  }
  return out;
}

}  // namespace row::experiment
