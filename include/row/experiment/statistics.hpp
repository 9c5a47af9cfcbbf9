#pragma once
/// @file
/// @brief The statistics the experiments report: mean with its 95 % confidence half-width, capped share, success
/// rate within a budget. Pure functions.

#include <cstddef>
#include <vector>

namespace row::experiment {

/// One lane-change trial as the statistics see it.
struct TrialOutcome {
  bool completed = false;  ///< the ego reached the target lane before the cap
  double time_s = 0.0;     ///< time cost: to completion, or the cap when not completed
  bool collided = false;
};

struct TimeSummary {
  std::size_t trials = 0;
  double mean_s = 0.0;        ///< mean time cost, capped trials counted at the cap
  double ci95_s = 0.0;        ///< 1.96 * s / sqrt(n), s the sample standard deviation (n - 1); 0 for n < 2
  double capped_share = 0.0;  ///< share of trials that did not complete before the cap
};

/// @return the mean, the 95 % half-width of its normal confidence interval, the capped share. Empty input: zeros.
TimeSummary summarize_time(const std::vector<TrialOutcome>& trials) noexcept;

/// @return the share of trials that completed with a time cost of at most `budget_s` (0 for empty input).
double success_rate(const std::vector<TrialOutcome>& trials, double budget_s) noexcept;

}  // namespace row::experiment
