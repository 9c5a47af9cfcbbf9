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
    : request_(std::move(request)), deadline_(request_.sent_at + feedback_window) {}

ResponseHandling RequesterSession::on_response(const MergeResponse& r, Time now) {
  if (r.request_id != request_.request_id) return ResponseHandling::unknown;
  if (r.from != request_.to || r.to != request_.from) return ResponseHandling::wrong_sender;
  if (ended() || now >= deadline_) return ResponseHandling::late;
  response_ = r;
  finish(r.decision == Decision::consent ? SessionEnd::consented : SessionEnd::rejected, now);
  return ResponseHandling::accepted;
}

void RequesterSession::on_observation(const ResponderObservation& o, Time now) {
  if (ended() || now >= deadline_ || !o.stream_fresh) return;
  if (o.accelerating) {
    finish(SessionEnd::rejected, now);  // Section 3.5.2: acceleration is an implicit reject
  } else if (o.decelerating) {
    finish(SessionEnd::consented, now);  // deceleration is an implicit consent
  }
}

std::optional<Time> RequesterSession::next_deadline() const noexcept {
  if (ended()) return std::nullopt;
  return deadline_;
}

void RequesterSession::on_deadline(Time now, const ResponderObservation& o) {
  if (ended() || now < deadline_) return;
  // Safety rule: silence is acquiescence only while f2 is visibly alive and not accelerating.
  finish(o.stream_fresh && !o.accelerating ? SessionEnd::acquiesced : SessionEnd::unsafe_silence, now);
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
