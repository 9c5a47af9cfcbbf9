#include "row/experiment/runner.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

namespace row::experiment {
namespace {

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::uint64_t splitmix64(std::uint64_t x) noexcept {
  std::uint64_t z = x + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

std::uint64_t trial_seed(std::uint64_t base, std::uint64_t point, std::uint64_t trial) noexcept {
  return splitmix64(splitmix64(splitmix64(base) ^ point) ^ trial);
}

unsigned worker_count(unsigned threads) noexcept {
  if (threads > 0) return threads;
  return std::max(1U, std::thread::hardware_concurrency());
}

void for_each_index(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& body,
                    const std::function<void(std::size_t)>& on_done) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex lock;
  std::exception_ptr first_error;
  auto work = [&] {
    for (;;) {
      if (failed.load(std::memory_order_relaxed)) return;
      const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= count) return;
      try {
        body(i);
      } catch (...) {
        const std::lock_guard<std::mutex> g(lock);
        if (!first_error) first_error = std::current_exception();
        failed = true;
        return;
      }
      if (on_done) {
        const std::lock_guard<std::mutex> g(lock);
        on_done(i);
      }
    }
  };
  const unsigned n =
      static_cast<unsigned>(std::min<std::size_t>(worker_count(threads), std::max<std::size_t>(count, 1)));
  std::vector<std::thread> workers;
  workers.reserve(n > 0 ? n - 1 : 0);
  for (unsigned t = 1; t < n; ++t) workers.emplace_back(work);
  work();  // the calling thread is worker 0
  for (auto& w : workers) w.join();
  if (first_error) std::rethrow_exception(first_error);
}

void run_trials_indexed(std::size_t points, std::size_t trials, const RunnerOptions& options,
                        const std::function<void(std::size_t, std::size_t, std::uint64_t)>& run) {
  const std::size_t total = points * trials;
  std::vector<std::size_t> left(points, trials);  // guarded by for_each_index's lock (on_done)
  std::size_t done = 0;
  const std::size_t report_every = std::max<std::size_t>(1, total / 500);
  ProgressSink* progress = options.progress;
  if (progress) progress->advanced(0, total);
  for_each_index(
      total, options.threads,
      [&](std::size_t i) {
        const std::size_t point = i / trials;
        const std::size_t trial = i % trials;
        const std::uint64_t key = options.point_keys.empty() ? point : options.point_keys.at(point);
        run(point, trial, trial_seed(options.base_seed, key, trial));
      },
      [&](std::size_t i) {
        ++done;
        if (!progress) return;
        if (done % report_every == 0 || done == total) progress->advanced(done, total);
        if (--left[i / trials] == 0) progress->point_done(i / trials);
      });
  if (progress) progress->finished();
}

StderrProgress::StderrProgress(std::string title, std::function<std::string(std::size_t)> label)
    : title_(std::move(title)), label_(std::move(label)), tty_(::isatty(2) != 0), started_s_(wall_seconds()) {}

void StderrProgress::advanced(std::size_t done, std::size_t total) {
  done_ = done;
  total_ = total;
  if (!tty_ || total == 0) return;
  constexpr int bar_width = 40;
  const double share = static_cast<double>(done) / static_cast<double>(total);
  const int filled = static_cast<int>(share * bar_width);
  const double elapsed = wall_seconds() - started_s_;
  const double eta = done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0.0;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(bar_width, '.');
  std::fprintf(stderr, "\r%s [%s] %5.1f%%  %zu/%zu trials  %.0f s, ~%.0f s left ", title_.c_str(), bar.c_str(),
               100.0 * share, done, total, elapsed, eta);
  std::fflush(stderr);
}

void StderrProgress::point_done(std::size_t point) {
  if (tty_) return;
  std::fprintf(stderr, "%s: %s done (%.0f s)\n", title_.c_str(), label_ ? label_(point).c_str() : "",
               wall_seconds() - started_s_);
}

void StderrProgress::finished() {
  if (tty_) std::fprintf(stderr, "\n");
  std::fprintf(stderr, "%s: %zu trials in %.1f s\n", title_.c_str(), total_, wall_seconds() - started_s_);
}

}  // namespace row::experiment
