#include "row/protocol/requester.hpp"

#include <utility>

namespace row {

const char* to_string(SessionEnd e) noexcept {
  switch (e) {
    case SessionEnd::consented: return "consented";
    case SessionEnd::rejected: return "rejected";
    case SessionEnd::acquiesced: return "acquiesced";
    case SessionEnd::unsafe_silence: return "unsafe_silence";
    case SessionEnd::cancelled: return "cancelled";
    case SessionEnd::aborted: return "aborted";
    case SessionEnd::unanswered: return "unanswered";
  }
  return "unknown";
}

const char* to_string(ResponseHandling h) noexcept {
  switch (h) {
    case ResponseHandling::accepted: return "accepted";
    case ResponseHandling::unknown: return "unknown";
    case ResponseHandling::wrong_sender: return "wrong_sender";
    case ResponseHandling::late: return "late";
  }
  return "unknown";
}

RequesterSession::RequesterSession(MergeRequest request, Duration feedback_window)
    : request_(std::move(request)), deadline_(request_.sent_at + feedback_window), last_sent_(request_.sent_at) {}

ResponseHandling RequesterSession::on_response(const MergeResponse& r, Time now) {
  if (r.request_id != request_.request_id) return ResponseHandling::unknown;
  if (r.from != request_.to || r.to != request_.from) return ResponseHandling::wrong_sender;
  if (ended() || now >= deadline_) return ResponseHandling::late;
  response_ = r;
  if (r.decision == Decision::reject) reject_reason_ = r.reason;
  finish(r.decision == Decision::consent ? SessionEnd::consented : SessionEnd::rejected, now);
  return ResponseHandling::accepted;
}

void RequesterSession::on_echo(const VehicleState& f2, Time now) {
  if (ended() || now >= deadline_ || !f2.negotiates || f2.id != request_.to) return;
  if (f2.echo_to != request_.from || f2.echo_request != request_.request_id) return;
  if (f2.echo_answer == EchoAnswer::heard) heard_ = true;
  if (f2.echo_answer != EchoAnswer::consent && f2.echo_answer != EchoAnswer::reject) return;
  answered_by_echo_ = true;
  if (f2.echo_answer == EchoAnswer::reject) reject_reason_ = f2.echo_reason;
  finish(f2.echo_answer == EchoAnswer::consent ? SessionEnd::consented : SessionEnd::rejected, now);
}

void RequesterSession::on_observation(const ResponderObservation& o, Time now) {
  if (ended() || now >= deadline_ || !o.stream_fresh) return;
  if (o.negotiates && !heard_) return;  // version 2: motion answers only a request f2 says it heard
  if (o.accelerating) {
    finish(SessionEnd::rejected, now);  // Section 3.5.2: acceleration is an implicit reject
  } else if (o.decelerating && !(o.negotiates && o.granted_to_other)) {
    finish(SessionEnd::consented, now);  // deceleration is an implicit consent
  }
}

std::optional<MergeRequest> RequesterSession::resend(Time now) {
  if (ended() || now >= deadline_ || heard_ || sends_ >= max_request_sends) return std::nullopt;
  if (now - last_sent_ < request_resend_interval) return std::nullopt;
  ++sends_;
  last_sent_ = now;
  MergeRequest again = request_;
  again.sent_at = now;  // written in this step, so stamped with it (docs/protocol.md 1.4)
  return again;
}

std::optional<Time> RequesterSession::next_deadline() const noexcept {
  if (ended()) return std::nullopt;
  return deadline_;
}

void RequesterSession::on_deadline(Time now, const ResponderObservation& o) {
  if (ended() || now < deadline_) return;
  // Safety rule: silence is acquiescence only while f2 is visibly alive and not accelerating; from a negotiating
  // f2, only after its state said it heard the request, and only while it grants nobody else.
  // (An open session's request was acknowledged exactly when it was heard: an echoed answer in words ends it.)
  const bool calm = o.stream_fresh && !o.accelerating && !(o.negotiates && o.granted_to_other);
  if (o.negotiates && !heard_) {
    finish(SessionEnd::unanswered, now);
  } else {
    finish(calm ? SessionEnd::acquiesced : SessionEnd::unsafe_silence, now);
  }
}

void RequesterSession::cancel(Time now) {
  if (!ended()) finish(SessionEnd::cancelled, now);
}

void RequesterSession::abort(Time now) {
  if (!ended()) finish(SessionEnd::aborted, now);
}

void RequesterSession::finish(SessionEnd e, Time now) {
  end_ = e;
  ended_at_ = now;
}

}  // namespace row
