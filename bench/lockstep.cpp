#include "bench/lockstep.hpp"

#include <algorithm>

#include "bench/monotonic.hpp"

namespace row::bench {

void StepTimes::on_step(std::int64_t k) {
  step_.push_back(k);
  at_.push_back(monotonic_now());
}

std::optional<double> StepTimes::speedup(Duration step) const {
  if (at_.size() < 2) return std::nullopt;
  const double wall = stepping_s();
  if (wall <= 0.0) return std::nullopt;
  return to_seconds(step * stepped()) / wall;
}

double StepTimes::stepping_s() const {
  if (at_.size() < 2) return 0.0;
  return to_seconds(at_.back() - at_.front());
}

std::vector<double> StepTimes::intervals_ms() const {
  std::vector<double> out;
  for (std::size_t i = 1; i < at_.size(); ++i) out.push_back(to_seconds(at_[i] - at_[i - 1]) * 1000.0);
  std::sort(out.begin(), out.end());
  return out;
}

double StepTimes::startup_s(Time start) const { return at_.empty() ? 0.0 : to_seconds(at_.front() - start); }

}  // namespace row::bench
