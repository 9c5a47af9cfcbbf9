#pragma once
/// @file
/// @brief Fitting the one free parameter that sets the levels of Fig 9, the search speed
/// (`Params::drop_back_speed_delta_mps`), to the paper's one quantitative anchor of Fig 9: "When lambda > 1160 veh/h,
/// the time cost [of RSS] of more than 2 minutes becomes unbearable" (Section 5), read as: the RSS mean time cost is
/// 120 s at 1160 veh/h.
///
/// Bisection on the mean time cost with common random numbers: every candidate value runs the same trials (the same
/// seeds, trial_seed of the anchor's point key), and a faster search speed changes only how the ego moves and how
/// far back the generated traffic reaches (vehicles are generated front to back, so the ones near the ego are the
/// same), so the mean's differences between candidates come from the parameter, not from the draws.
///
/// The interval: the mean at the fit is an estimate with a 95 % half-width h; the interval holds the search speeds
/// whose estimated mean lies within [target - h, target + h], found by two more bisections on the same trials.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "row/experiment/lane_change.hpp"
#include "row/experiment/statistics.hpp"

namespace row::experiment {

/// The search speed every `row experiment` run uses unless `--drop-back` says otherwise: the fit of
/// `row experiment calibrate --trials 1000 --threads 2` (12.27 m/s; 95 % interval [11.32, 13.22] m/s;
/// docs/experiments.md, "Calibration"). The levels of Fig 9 follow from it, and every other claim of the paper is
/// then an out-of-sample prediction (comparison.md). Fleets and scenarios keep Params' own value (3 m/s): a
/// scenario describes a manoeuvre, an experiment reproduces the paper's levels.
inline constexpr double calibrated_drop_back_mps = 12.27;

/// Where a decreasing function crosses a target: the bracket [lo, hi] with f(lo) > target >= f(hi), narrowed to
/// `tolerance`.
struct Crossing {
  double lo = 0.0;
  double hi = 0.0;
  /// @return the bracket's midpoint, the fit.
  double mid() const noexcept { return (lo + hi) / 2.0; }
};

/// @brief Bisects a decreasing `f` for `target` between `lo` and `hi` until the bracket is at most `tolerance` wide.
/// `f` may be noisy (a Monte Carlo mean): the bracket keeps f(lo) > target >= f(hi) for the values it evaluated,
/// whether or not f is monotone between them.
/// @param known values of f already computed (x, f(x)), e.g. by an earlier bisection on the same f: the search starts
/// from the narrowest bracket they give inside [lo, hi].
/// @return std::nullopt when f(lo) > target >= f(hi) does not hold (the target is not bracketed), or when lo >= hi
/// or a bound or the tolerance is not finite or the tolerance is not positive.
std::optional<Crossing> bisect_decreasing(const std::function<double(double)>& f, double lo, double hi, double target,
                                          double tolerance, const std::vector<std::pair<double, double>>& known = {});

/// The anchor: an arm at a flow and the mean time cost it should have there.
struct CalibrationAnchor {
  StrategyArm arm{StrategyKind::rss, 0.0};
  double flow_veh_h = 1160.0;
  double mean_time_s = 120.0;
};

struct CalibrationSpec {
  CalibrationAnchor anchor;
  double lo_mps = 1.0;          ///< the search speed's bracket, m/s
  double hi_mps = 19.0;         ///< (below the trials' lane speed, 20 m/s: 20 would stop the ego)
  double tolerance_mps = 0.05;  ///< each bisection stops when its bracket is this narrow
  std::size_t trials = 1000;    ///< trials per candidate value; the same seeds for every value
};

/// One candidate value and the anchor's time cost there.
struct CalibrationEvaluation {
  double drop_back_mps = 0.0;
  TimeSummary time;
};

struct CalibrationResult {
  std::vector<CalibrationEvaluation> evaluations;  ///< every value run, in the order run
  std::optional<double> fit_mps;                   ///< std::nullopt: the bracket does not hold the target
  TimeSummary at_fit;                              ///< the anchor's time cost at the fit
  /// The search speeds whose mean lies within the 95 % half-width of the target (at_fit.ci95_s); either bound is
  /// std::nullopt when the bracket ends before the mean gets there.
  std::optional<double> interval_lo_mps;
  std::optional<double> interval_hi_mps;
};

/// @return the anchor's trials at search speed `drop_back_mps`: `base` with that speed, the anchor's arm and flow.
sim::MergeTrialSetup calibration_setup(const sim::MergeTrialSetup& base, const CalibrationAnchor& anchor,
                                       double drop_back_mps);

/// @brief Runs the fit: bisection for the anchor's mean time, then for the two ends of the interval.
/// Deterministic for a seed whatever `options.threads`. `on_evaluation` (may be empty) is called after each value.
CalibrationResult calibrate(const sim::MergeTrialSetup& base, const CalibrationSpec& spec, RunnerOptions options,
                            const std::function<void(const CalibrationEvaluation&)>& on_evaluation = {});

/// @return the evaluations as CSV: drop_back_mps,mean_s,ci95_s,capped_share,trials (sorted by value).
std::string to_csv(const CalibrationResult& result);

}  // namespace row::experiment
