#include "row/fleet/step_observer.hpp"

#include <limits>

namespace row::fleet {

bool StepObserver::dropped(const Message& m) const {
  const auto it = dropped_.find(sender_of(m));
  if (it == dropped_.end()) return false;
  const auto k = written_in_step(m, step_);
  return k && *k >= it->second;
}

void StepObserver::add(const Message& m) {
  if (!dropped(m)) inbox_.add(m);
}

void StepObserver::drop(const VehicleId& sender, Step from) {
  const auto [it, fresh] = dropped_.emplace(sender, from);
  if (!fresh && it->second <= from) return;
  it->second = from;
  // Refile what is held, without the dropped samples.
  for (const auto& m : inbox_.take(std::numeric_limits<Step>::max())) {
    if (!dropped(m)) inbox_.add(m);
  }
}

std::size_t StepObserver::release(const ClockMaster& master,
                                  const std::function<void(Step, const std::vector<Message>&)>& on_step) {
  std::size_t released = 0;
  for (;;) {
    const auto total = master.written_in(next_);
    if (!total || inbox_.count(next_) < *total) return released;
    on_step(next_, inbox_.take(next_));
    ++next_;
    ++released;
  }
}

void RunTally::add_step(const std::vector<Message>& messages) {
  for (const auto& m : messages) {
    if (const auto* r = std::get_if<MergeRequest>(&m)) {
      if (asked_.emplace(std::make_pair(r->from, r->request_id), Asked{r->to}).second) ++tallies_[r->from].requests;
    } else if (const auto* a = std::get_if<MergeResponse>(&m)) {
      auto it = asked_.find({a->to, a->request_id});
      if (it == asked_.end() || it->second.to != a->from) {
        uncounted_.push_back({*a, it == asked_.end() ? std::nullopt : std::optional<VehicleId>(it->second.to)});
        continue;
      }
      if (it->second.answered) continue;  // a repeated answer
      it->second.answered = true;
      ++(a->decision == Decision::consent ? tallies_[a->to].consents : tallies_[a->to].rejects);
    } else if (const auto* s = std::get_if<MergeStatus>(&m)) {
      auto& t = tallies_[s->vehicle];
      t.last_status = *s;
      if (s->phase == MergePhase::returned) ++t.returns;
    }
  }
  for (auto& [id, t] : tallies_) {
    std::uint32_t unanswered = 0;
    for (const auto& [key, asked] : asked_) unanswered += key.first == id && !asked.answered;
    t.unanswered = unanswered;
  }
}

}  // namespace row::fleet
