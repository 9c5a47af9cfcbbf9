#include "row/fleet/lockstep.hpp"

#include <algorithm>

#include "row/protocol/message_text.hpp"

namespace row::fleet {
namespace {

std::optional<Step> on_grid(Time t, Duration step) {
  if (step.count() <= 0 || t.count() % step.count() != 0) return std::nullopt;
  return t.count() / step.count();
}

}  // namespace

std::optional<Step> written_in_step(const Message& m, Duration step) noexcept {
  switch (topic_of(m)) {
    case Topic::vehicle_state: {
      const auto k = on_grid(std::get<VehicleState>(m).stamp, step);
      return k ? std::optional<Step>(*k - 1) : std::nullopt;
    }
    case Topic::merge_intent: return on_grid(std::get<MergeIntent>(m).stamp, step);
    case Topic::merge_request: return on_grid(std::get<MergeRequest>(m).sent_at, step);
    case Topic::merge_response: return on_grid(std::get<MergeResponse>(m).sent_at, step);
    case Topic::merge_status: return on_grid(std::get<MergeStatus>(m).stamp, step);
    case Topic::clock_tick:
    case Topic::step_report: return std::nullopt;
  }
  return std::nullopt;
}

bool StepInbox::add(const Message& m) {
  const auto k = written_in_step(m, step_);
  if (!k) return false;
  by_step_[*k].insert(m);
  return true;
}

std::size_t StepInbox::count(Step k) const noexcept {
  const auto it = by_step_.find(k);
  return it == by_step_.end() ? 0 : it->second.size();
}

std::set<VehicleId> StepInbox::senders(Step k) const {
  std::set<VehicleId> out;
  if (const auto it = by_step_.find(k); it != by_step_.end()) {
    for (const auto& m : it->second) out.insert(sender_of(m));
  }
  return out;
}

std::vector<Message> StepInbox::take(Step k) {
  std::vector<Message> out;
  while (!by_step_.empty() && by_step_.begin()->first <= k) {
    auto& v = by_step_.begin()->second;
    out.insert(out.end(), v.begin(), v.end());
    by_step_.erase(by_step_.begin());
  }
  std::stable_sort(out.begin(), out.end(), canonical_less);  // older steps first came first; one canonical order
  return out;
}

}  // namespace row::fleet
