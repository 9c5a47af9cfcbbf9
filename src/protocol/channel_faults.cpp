#include "row/protocol/channel_faults.hpp"

#include <algorithm>

namespace row {
namespace {

std::optional<std::size_t> slot_of(Topic t) noexcept {
  switch (t) {
    case Topic::vehicle_state: return 0;
    case Topic::merge_intent: return 1;
    case Topic::merge_request: return 2;
    case Topic::merge_response: return 3;
    case Topic::merge_status: return 4;
    default: return std::nullopt;
  }
}

}  // namespace

bool ChannelFaults::any() const noexcept {
  return std::any_of(topics.begin(), topics.end(), [](const TopicFaults& t) { return t.any(); });
}

TopicFaults& ChannelFaults::of(Topic t) { return topics.at(slot_of(t).value_or(topics.size())); }
const TopicFaults& ChannelFaults::of(Topic t) const { return topics.at(slot_of(t).value_or(topics.size())); }

std::optional<Topic> faultable_topic(std::string_view name) noexcept {
  for (Topic t :
       {Topic::vehicle_state, Topic::merge_intent, Topic::merge_request, Topic::merge_response, Topic::merge_status}) {
    const std::string_view full = topic_name(t);
    if (name == full || (full.substr(0, 4) == "row_" && name == full.substr(4))) return t;
  }
  return std::nullopt;
}

FaultyChannel::FaultyChannel(const ChannelFaults& faults, std::uint64_t seed, Duration step)
    : faults_(faults), rng_(seed), step_(step) {}

Time FaultyChannel::later(Time now, Duration by) const noexcept {
  if (step_.count() <= 0 || by.count() <= 0) return now + by;
  const auto steps = (by.count() + step_.count() - 1) / step_.count();
  return now + step_ * steps;
}

void FaultyChannel::push(const Message& m, Time now) {
  const auto slot = slot_of(topic_of(m));
  if (!slot || !faults_.topics[*slot].any()) {
    held_.push_back({now, next_order_++, m});
    ++stats_.passed;
    return;
  }
  const TopicFaults& f = faults_.topics[*slot];
  // Draw every decision for every sample, whatever the outcome, so one setting does not shift the others' draws.
  const bool drop = rng_.uniform() < f.drop;
  const bool dup = rng_.uniform() < f.duplicate;
  const bool reorder = rng_.uniform() < f.reorder;
  if (drop) {
    ++stats_.dropped;
    return;
  }
  const Duration unit = step_.count() > 0 ? step_ : std::max(f.delay, Duration{std::chrono::milliseconds{1}});
  Time due = later(now, f.delay);
  if (f.delay.count() > 0) ++stats_.delayed;
  if (reorder) {
    due += unit;
    ++stats_.reordered;
  }
  held_.push_back({due, next_order_++, m});
  ++stats_.passed;
  if (dup) {
    held_.push_back({due + unit, next_order_++, m});
    ++stats_.duplicated;
  }
}

void FaultyChannel::pop_due(Time now, std::vector<Message>& out) {
  std::stable_sort(held_.begin(), held_.end(),
                   [](const Held& a, const Held& b) { return a.due != b.due ? a.due < b.due : a.order < b.order; });
  auto it = held_.begin();
  for (; it != held_.end() && it->due <= now; ++it) out.push_back(std::move(it->m));
  held_.erase(held_.begin(), it);
}

}  // namespace row
