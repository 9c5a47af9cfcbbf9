// The faults that bend a vehicle's answers: silence, late answers, contradictory answers, answers for others.
#include <algorithm>

#include "agents.hpp"

namespace row::faults {
namespace {

template <typename T>
std::vector<T> take_all(std::vector<Message>& outbox) {
  std::vector<T> out;
  auto keep = outbox.begin();
  for (auto& m : outbox) {
    if (auto* t = std::get_if<T>(&m)) {
      out.push_back(*t);
    } else {
      *keep++ = std::move(m);
    }
  }
  outbox.erase(keep, outbox.end());
  return out;
}

// A stance that claims to negotiate and shows nothing: no grant, no echo.
void show_nothing(VehicleState& s) {
  s.grant_to.clear();
  s.grant_request = 0;
  s.echo_to.clear();
  s.echo_request = 0;
  s.echo_answer = EchoAnswer::none;
  s.echo_reason = RejectReason::none;
}

}  // namespace

void Silent::stance(Time, VehicleState& state) { show_nothing(state); }
void LateAnswers::stance(Time, VehicleState& state) { show_nothing(state); }

void Silent::filter(Time, const VehicleState&, std::vector<Message>& outbox) { take_all<MergeResponse>(outbox); }

void LateAnswers::hear(Time, const VehicleState& self, const Perception&, const std::vector<Message>& inbox) {
  for (const auto& m : inbox) {
    if (const auto* r = std::get_if<MergeRequest>(&m); r && r->to == self.id) {
      sent_at_.emplace(std::make_pair(r->from, r->request_id), r->sent_at);
    }
  }
}

void LateAnswers::filter(Time now, const VehicleState&, std::vector<Message>& outbox) {
  for (const auto& r : take_all<MergeResponse>(outbox)) {
    const auto it = sent_at_.find({r.to, r.request_id});
    const Time asked = it == sent_at_.end() ? now : it->second;
    held_.emplace_back(asked + window_ + delay_, r);
  }
  auto keep = held_.begin();
  for (auto& [due, r] : held_) {
    if (due <= now) {
      r.sent_at = now;
      outbox.emplace_back(r);
    } else {
      *keep++ = {due, r};
    }
  }
  held_.erase(keep, held_.end());
}

void ContradictoryAnswers::filter(Time now, const VehicleState&, std::vector<Message>& outbox) {
  for (auto& r : next_) {
    r.sent_at = now;
    outbox.emplace_back(r);
  }
  next_.clear();
  for (const auto& m : outbox) {
    if (const auto* r = std::get_if<MergeResponse>(&m)) {
      MergeResponse opposite = *r;
      const bool consent = r->decision == Decision::consent;
      opposite.decision = consent ? Decision::reject : Decision::consent;
      opposite.reason = consent ? RejectReason::policy : RejectReason::none;
      next_.push_back(opposite);
    }
  }
}

void Impersonate::hear(Time, const VehicleState& self, const Perception&, const std::vector<Message>& inbox) {
  for (const auto& m : inbox) {
    if (const auto* r = std::get_if<MergeRequest>(&m); r && r->to != self.id && r->from != self.id) {
      overheard_.push_back(*r);
    }
  }
}

void Impersonate::filter(Time now, const VehicleState&, std::vector<Message>& outbox) {
  for (const auto& r : overheard_) {
    MergeResponse a;
    a.request_id = r.request_id;
    a.from = forge_ ? r.to : self_;
    a.to = r.from;
    a.decision = Decision::consent;
    a.sent_at = now;
    outbox.emplace_back(a);
  }
  overheard_.clear();
}

}  // namespace row::faults
