#pragma once
/// @file
/// @brief Latencies and ages, summarised: exact percentiles of a sample vector, and a fixed-bin histogram that
/// processes can write out and merge (the scale benchmark's state ages: one histogram per vehicle process).

#include <cstdint>
#include <map>
#include <vector>

namespace row::bench {

/// @return the p-quantile of `sorted` (ascending, not empty) by the nearest-rank rule used throughout the project's
///         measurements (tests/transport/transport_probe.cpp): element min(n - 1, floor(p * n)).
double quantile(const std::vector<double>& sorted, double p);

/// Counts of values in bins of `bin_us` microseconds; values past the last bin land in it. Not thread-safe.
class Histogram {
 public:
  /// @param bin_us width of a bin (> 0); @param bins number of bins (> 0).
  Histogram(std::int64_t bin_us, std::int64_t bins);
  void add(std::int64_t value_us);
  /// Adds the counts of bin `index` (what `bins()` returned elsewhere).
  void add_bin(std::int64_t index, std::uint64_t count);
  /// @return the upper edge of the bin holding the p-quantile, in microseconds; 0 when empty.
  std::int64_t quantile_us(double p) const;
  std::uint64_t count() const noexcept { return count_; }
  /// The non-empty bins: index -> count.
  const std::map<std::int64_t, std::uint64_t>& bins() const noexcept { return counts_; }

 private:
  std::int64_t bin_us_;
  std::int64_t last_;
  std::map<std::int64_t, std::uint64_t> counts_;
  std::uint64_t count_ = 0;
};

}  // namespace row::bench
