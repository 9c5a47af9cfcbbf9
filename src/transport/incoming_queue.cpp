#include <utility>

#include "row/transport/backend.hpp"

namespace row::transport {

void IncomingQueue::push(Incoming item) { push(std::move(item), std::nullopt); }

void IncomingQueue::push(Incoming item, std::optional<std::string> partition) {
  bool wake = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    items_.push_back(Received{std::move(item), std::move(partition)});
    wake = !wake_filter_ || wake_filter_(items_.back().item);
    if (wake) ++waking_;
  }
  // Not woken: the item waits for the consumer's next take (its own step or a waking item), and no thread is
  // scheduled for it now (docs/performance.md, "Negotiation latency against raw DDS").
  if (wake) ready_.notify_all();
}

void IncomingQueue::take(std::vector<Incoming>& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& received : items_) out.push_back(std::move(received.item));
  items_.clear();
  waking_ = 0;
}

void IncomingQueue::take(std::vector<Received>& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& received : items_) out.push_back(std::move(received));
  items_.clear();
  waking_ = 0;
}

bool IncomingQueue::wait_for(std::chrono::nanoseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait_for(lock, timeout, [this] { return waking_ > 0 || interrupted_; });
  return !items_.empty();
}

void IncomingQueue::interrupt() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    interrupted_ = true;
  }
  ready_.notify_all();
}

void IncomingQueue::set_wake_filter(WakeFilter filter) {
  std::lock_guard<std::mutex> lock(mutex_);
  wake_filter_ = std::move(filter);
}

}  // namespace row::transport
