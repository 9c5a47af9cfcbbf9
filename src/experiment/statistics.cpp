#include "row/experiment/statistics.hpp"

#include <cmath>

namespace row::experiment {

TimeSummary summarize_time(const std::vector<TrialOutcome>& trials) noexcept {
  TimeSummary s;
  s.trials = trials.size();
  if (trials.empty()) return s;
  const double n = static_cast<double>(trials.size());
  double sum = 0.0;
  std::size_t capped = 0;
  for (const auto& t : trials) {
    sum += t.time_s;
    capped += t.completed ? 0 : 1;
  }
  s.mean_s = sum / n;
  s.capped_share = static_cast<double>(capped) / n;
  if (trials.size() >= 2) {
    double squares = 0.0;  // two passes: no cancellation
    for (const auto& t : trials) squares += (t.time_s - s.mean_s) * (t.time_s - s.mean_s);
    s.ci95_s = 1.96 * std::sqrt(squares / (n - 1.0)) / std::sqrt(n);
  }
  return s;
}

double success_rate(const std::vector<TrialOutcome>& trials, double budget_s) noexcept {
  if (trials.empty()) return 0.0;
  std::size_t ok = 0;
  for (const auto& t : trials) ok += (t.completed && t.time_s <= budget_s) ? 1 : 0;
  return static_cast<double>(ok) / static_cast<double>(trials.size());
}

}  // namespace row::experiment
