#pragma once
/// @file
/// @brief Where a raw pinger's listener leaves the id of the newest reply, and the pinger waits for it.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>

namespace row::bench {

/// Thread-safe: the vendor's listener thread calls arrive(), the pinger's thread await().
class ReplySlot {
 public:
  /// Records that the reply to `id`, written by the echo at `written_ns` (CLOCK_MONOTONIC), was read; wakes the
  /// waiter.
  void arrive(std::uint64_t id, std::int64_t written_ns) {
    {
      const std::lock_guard<std::mutex> lock{mutex_};
      newest_ = id;
      written_ns_ = written_ns;
    }
    ready_.notify_one();
  }
  /// @return when the echo wrote the reply to `id`, once that reply (or a later one) arrived within `timeout`.
  std::optional<std::int64_t> await(std::uint64_t id, std::chrono::nanoseconds timeout) {
    std::unique_lock<std::mutex> lock{mutex_};
    if (!ready_.wait_for(lock, timeout, [&] { return newest_ >= id; })) return std::nullopt;
    return written_ns_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::uint64_t newest_ = 0;
  std::int64_t written_ns_ = 0;
};

}  // namespace row::bench
