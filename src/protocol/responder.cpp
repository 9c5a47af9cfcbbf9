#include "row/protocol/responder.hpp"

#include <algorithm>

#include "row/model/areas.hpp"

namespace row {

const char* to_string(Answer a) noexcept {
  switch (a) {
    case Answer::consent: return "consent";
    case Answer::reject: return "reject";
    case Answer::silent_consent: return "silent_consent";
    case Answer::silent_reject: return "silent_reject";
  }
  return "unknown";
}

EchoAnswer echo_of(Answer a) noexcept {
  switch (a) {
    case Answer::consent: return EchoAnswer::consent;
    case Answer::reject: return EchoAnswer::reject;
    case Answer::silent_consent:
    case Answer::silent_reject: return EchoAnswer::heard;
  }
  return EchoAnswer::heard;
}

RejectReason ResponderPolicy::reject_reason(const MergeRequest& r, const ResponderContext& c) const {
  if (!request_fits_lanes(r, c)) return RejectReason::bad_request;
  return request_is_safe(c) ? RejectReason::policy : RejectReason::unsafe_gap;
}

bool request_is_safe(const ResponderContext& c) noexcept {
  if (!c.requester_speed_mps || !c.gap_to_requester_m) return false;
  const auto forbidden = forbidden_f2(*c.requester_speed_mps, c.own_speed_mps, c.params);
  return forbidden && *c.gap_to_requester_m >= *forbidden;
}

bool request_fits_lanes(const MergeRequest& r, const ResponderContext& c) noexcept {
  const bool own = r.target_lane == c.own_lane || r.target_lane == c.own_target_lane;
  return own && c.requester_lane != r.target_lane;
}

Answer RationalResponder::answer(const MergeRequest& r, const ResponderContext& c, Rng&) {
  return request_fits_lanes(r, c) && request_is_safe(c) ? Answer::consent : Answer::reject;
}

Answer ProbabilisticResponder::answer(const MergeRequest& r, const ResponderContext& c, Rng& rng) {
  // Draw first, so that the random stream does not depend on the geometry.
  const bool willing = rng.bernoulli(p_);
  return willing && request_fits_lanes(r, c) && request_is_safe(c) ? Answer::consent : Answer::reject;
}

Answer HumanLikeResponder::answer(const MergeRequest&, const ResponderContext&, Rng& rng) {
  return rng.bernoulli(p_) ? Answer::silent_consent : Answer::silent_reject;
}

ResponderEndpoint::ResponderEndpoint(VehicleId self, std::unique_ptr<ResponderPolicy> policy)
    : self_(std::move(self)), policy_(std::move(policy)) {}

std::optional<MergeResponse> ResponderEndpoint::on_request(const MergeRequest& request, const ResponderContext& context,
                                                           Time now, Rng& rng) {
  if (request.to != self_) {
    ++stats_.not_addressed;
    return std::nullopt;
  }
  if (request.request_id == 0) {
    // 0 means "no request": validation refuses it at the seam; this guards a caller that skips validation, since a
    // grant with grant_request 0 is a stance no state may show (the responder's states would all be refused).
    ++stats_.malformed;
    return std::nullopt;
  }
  const auto key = std::make_pair(request.from, request.request_id);
  if (auto it = answered_.find(key); it != answered_.end()) {
    ++stats_.duplicates;
    last_answer_ = it->second.first;
    echo_until(key, now + context.params.feedback_window);
    // The same answer, stamped with the step it is written in (a message is stamped with its step, Section 1.4):
    // a lockstep receiver files it under the step its sender counts it in.
    std::optional<MergeResponse> repeat = it->second.second;
    if (repeat) repeat->sent_at = now;
    return repeat;
  }
  Answer answer;
  RejectReason reason = RejectReason::none;
  if (granted_to_ && *granted_to_ != request.from) {
    ++stats_.busy;
    answer = Answer::reject;
    reason = RejectReason::busy;
  } else {
    answer = policy_->answer(request, context, rng);
    if (answer == Answer::reject) reason = policy_->reject_reason(request, context);
  }
  if (answer == Answer::consent || answer == Answer::silent_consent) {
    granted_to_ = request.from;
    granted_request_ = request.request_id;
  }
  ++stats_.answered;
  last_answer_ = answer;

  std::optional<MergeResponse> response;
  if (answer == Answer::consent || answer == Answer::reject) {
    MergeResponse r;
    r.request_id = request.request_id;
    r.from = self_;
    r.to = request.from;
    r.decision = answer == Answer::consent ? Decision::consent : Decision::reject;
    r.reason = reason;
    r.sent_at = now;
    response = r;
  }
  answered_.emplace(key, std::make_pair(answer, response));
  echo_until(key, now + context.params.feedback_window);
  return response;
}

void ResponderEndpoint::echo_until(const std::pair<VehicleId, RequestId>& key, Time until) {
  for (auto& [k, end] : echoing_) {
    if (k == key) {
      end = until;
      return;
    }
  }
  echoing_.emplace_back(key, until);
}

std::optional<AnswerEcho> ResponderEndpoint::echo(Time now, std::uint64_t turn) {
  echoing_.erase(std::remove_if(echoing_.begin(), echoing_.end(), [now](const auto& e) { return e.second <= now; }),
                 echoing_.end());
  if (echoing_.empty()) return std::nullopt;
  const auto& key = echoing_[turn % echoing_.size()].first;
  const auto& [answer, response] = answered_.at(key);
  AnswerEcho e;
  e.to = key.first;
  e.request = key.second;
  e.answer = echo_of(answer);
  if (response && response->decision == Decision::reject) e.reason = response->reason;
  return e;
}

void ResponderEndpoint::on_status(const MergeStatus& status) {
  if (status.phase != MergePhase::started) release(status.vehicle);
}

void ResponderEndpoint::release(const VehicleId& vehicle) {
  if (granted_to_ && *granted_to_ == vehicle) {
    granted_to_.reset();
    granted_request_ = 0;
  }
}

}  // namespace row
