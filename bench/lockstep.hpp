#pragma once
/// @file
/// @brief `row bench lockstep`: how many simulated seconds a lockstep fleet covers per wall-clock second.
///
/// The fleet is `row fleet`'s own run (the clock master, one `row vehicle` process per vehicle); the benchmark only
/// notes, on CLOCK_MONOTONIC, the instant the fleet released each step (every vehicle had reported it and the
/// recorder held its samples). The speedup is taken between the first and the last released step, so that start-up
/// (process start, discovery, the join) and the end (the closing tick, the exits) are not in it; they are reported
/// apart.

#include <cstdint>
#include <optional>
#include <vector>

#include "row/model/time.hpp"

namespace row::bench {

/// The instants a lockstep run released its steps. Not thread-safe: the fleet's loop calls on_step.
class StepTimes {
 public:
  /// Notes that step `k` was released now.
  void on_step(std::int64_t k);
  /// @return simulated seconds per wall second between the first and the last step released, or nullopt with
  ///         fewer than two steps. @param step the plan's step.
  std::optional<double> speedup(Duration step) const;
  /// @return the wall seconds between the first and the last step released.
  double stepping_s() const;
  /// @return the wall time between consecutive released steps, in milliseconds, ascending (where a step's time goes:
  ///         a spread around a timer's period points at that timer, docs/performance.md).
  std::vector<double> intervals_ms() const;
  /// @return the wall seconds from `start` to the first step released (start-up).
  double startup_s(Time start) const;
  /// @return how many steps lie between the first and the last released step (what speedup() covers).
  std::int64_t stepped() const noexcept { return step_.empty() ? 0 : step_.back() - step_.front(); }

 private:
  std::vector<std::int64_t> step_;
  std::vector<Time> at_;
};

struct LockstepResult {
  int vehicles = 0;
  std::int64_t steps = 0;    ///< steps timed: from the first released one to the last
  double simulated_s = 0.0;  ///< what those steps cover
  double stepping_wall_s = 0.0;
  double startup_wall_s = 0.0;
  double total_wall_s = 0.0;
  double speedup = 0.0;
  double step_wall_p50_ms = 0.0;  ///< wall time between two released steps
  double step_wall_p90_ms = 0.0;
  double step_wall_max_ms = 0.0;
};

}  // namespace row::bench
