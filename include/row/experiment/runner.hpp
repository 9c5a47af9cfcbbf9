#pragma once
/// @file
/// @brief A deterministic parallel runner for Monte Carlo experiments: every trial gets its seed from its place in
/// the experiment (base seed, point index, trial index), results are stored by index, so the output does not
/// depend on the number of threads or on which thread ran which trial.
///
/// @code
///   const std::vector<MergeOutcome> out = run_trials<MergeOutcome>(
///       points.size(), trials, {threads, base_seed, &progress},
///       [&](std::size_t point, std::size_t trial, std::uint64_t seed) { return run_one(points[point], seed); });
///   // out[point * trials + trial]
/// @endcode

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace row::experiment {

/// @return SplitMix64's finaliser of `x` (Steele, Lea, Flood 2014): a bijection of 64-bit values that mixes well.
std::uint64_t splitmix64(std::uint64_t x) noexcept;

/// @return the seed of trial `trial` of point `point` of an experiment seeded `base`:
/// splitmix64(splitmix64(splitmix64(base) ^ point) ^ trial). Pure; the same triple gives the same seed everywhere.
std::uint64_t trial_seed(std::uint64_t base, std::uint64_t point, std::uint64_t trial) noexcept;

/// Where the runner reports how far it is. Called from worker threads, serialised by the runner.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  /// `done` of `total` trials have finished (called at most a few hundred times per run).
  virtual void advanced(std::size_t done, std::size_t total) = 0;
  /// Every trial of point `point` has finished.
  virtual void point_done(std::size_t point) = 0;
  /// The run is over.
  virtual void finished() = 0;
};

/// @brief The progress of a run on stderr: a bar redrawn in place when stderr is a terminal, otherwise one line
/// per finished point (so logs stay readable). `label(point)` names a point in its line.
class StderrProgress final : public ProgressSink {
 public:
  StderrProgress(std::string title, std::function<std::string(std::size_t)> label);
  void advanced(std::size_t done, std::size_t total) override;
  void point_done(std::size_t point) override;
  void finished() override;

 private:
  std::string title_;
  std::function<std::string(std::size_t)> label_;
  bool tty_;
  double started_s_;
  std::size_t done_ = 0;
  std::size_t total_ = 0;
};

struct RunnerOptions {
  unsigned threads = 0;  ///< worker threads; 0: every core (std::thread::hardware_concurrency)
  std::uint64_t base_seed = 1;
  ProgressSink* progress = nullptr;  ///< may be null
  /// The identity of each point in the seed (trial_seed's `point`); empty: the point's index. A point keyed by what
  /// it is (strategy, flow) keeps its trials when other points are added or removed.
  std::vector<std::uint64_t> point_keys;
};

/// @return the number of workers `options.threads` asks for (0 means every core; at least 1).
unsigned worker_count(unsigned threads) noexcept;

/// @brief Runs `body(index)` for every index in [0, count) on `threads` workers (0: every core) that pull indices
/// from a shared atomic counter. `body` must be safe to call concurrently for different indices. An exception from
/// `body` stops the workers and is rethrown here (the first one).
/// @param on_done called after each index finishes, under a lock (for progress), may be empty.
void for_each_index(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& body,
                    const std::function<void(std::size_t)>& on_done = {});

/// @brief Runs `trials` trials of each of `points` points: result[point * trials + trial] =
/// trial_fn(point, trial, trial_seed(base_seed, key(point), trial)). Identical output for any thread count.
template <class Result, class TrialFn>
std::vector<Result> run_trials(std::size_t points, std::size_t trials, const RunnerOptions& options, TrialFn trial_fn);

/// The non-template core of run_trials: `run(point, trial, seed)` runs and stores one trial.
void run_trials_indexed(std::size_t points, std::size_t trials, const RunnerOptions& options,
                        const std::function<void(std::size_t point, std::size_t trial, std::uint64_t seed)>& run);

template <class Result, class TrialFn>
std::vector<Result> run_trials(std::size_t points, std::size_t trials, const RunnerOptions& options, TrialFn trial_fn) {
  std::vector<Result> out(points * trials);
  run_trials_indexed(points, trials, options, [&](std::size_t point, std::size_t trial, std::uint64_t seed) {
    out[point * trials + trial] = trial_fn(point, trial, seed);
  });
  return out;
}

}  // namespace row::experiment
