#include "bench/histogram.hpp"

#include <algorithm>

namespace row::bench {

double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const auto at = static_cast<std::size_t>(p * static_cast<double>(sorted.size()));
  return sorted[std::min(sorted.size() - 1, at)];
}

Histogram::Histogram(std::int64_t bin_us, std::int64_t bins)
    : bin_us_(std::max<std::int64_t>(1, bin_us)), last_(std::max<std::int64_t>(1, bins) - 1) {}

void Histogram::add(std::int64_t value_us) { add_bin(std::clamp<std::int64_t>(value_us / bin_us_, 0, last_), 1); }

void Histogram::add_bin(std::int64_t index, std::uint64_t count) {
  counts_[std::clamp<std::int64_t>(index, 0, last_)] += count;
  count_ += count;
}

std::int64_t Histogram::quantile_us(double p) const {
  if (count_ == 0) return 0;
  // The nearest rank, as quantile(): the element at floor(p * n), 0-based.
  const auto rank = std::min<std::uint64_t>(count_ - 1, static_cast<std::uint64_t>(p * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (const auto& [index, n] : counts_) {
    seen += n;
    if (seen > rank) return (index + 1) * bin_us_;
  }
  return (last_ + 1) * bin_us_;
}

}  // namespace row::bench
