#pragma once
/// @file
/// @brief The merging vehicle's side of one negotiation (Section 3.5.2), with no I/O.
///
/// A session starts when V_ego sends a MergeRequest to V_f2 and ends with a named reason:
///
/// @verbatim
///             response or echo consent / f2 decelerates (implicit)   -> consented
///   open --+- response or echo reject  / f2 accelerates (implicit)   -> rejected
///          +- window ends, f2 fresh and not accelerating             -> acquiesced
///          +- window ends, f2 stale, lost or accelerating            -> unsafe_silence (stay in lane)
///          +- window ends, a negotiating f2 never echoed the request -> unanswered (stay in lane)
///          +- cancel() (the gap went away, V_ego gave up)            -> cancelled
///          +- abort()  (f2's stream lost, intrusion, ...)            -> aborted
/// @endverbatim
///
/// Version 2 (docs/protocol.md 2.2): an f2 whose state says it `negotiates` echoes its answers in its state. Its
/// echo of this request counts as its response; implicit answers are read from its motion only after its state
/// echoed the request as heard (no answer in words), a deceleration only while its state shows no grant to
/// another vehicle, and silence is acquiescence only after such an echo. A request not yet echoed is sent again
/// (resend()). For an f2 that does not negotiate, the paper's rules of version 1 hold.
///
/// Time comes in as an argument. The window is half-open: a response at sent_at + window - 1 ns is in time; at
/// sent_at + window the window has closed, and on_deadline() at that instant ends the session.
///
/// @code
///   RequesterSession s(request, params.feedback_window);
///   s.on_response(response, now);           // when a response arrives
///   if (auto d = s.next_deadline(); d && now >= *d) s.on_deadline(now, observation);
///   if (s.ended()) use(*s.end());
/// @endcode

#include <cstdint>
#include <optional>

#include "row/protocol/messages.hpp"

namespace row {

enum class SessionEnd : std::uint8_t {
  consented = 0,
  rejected,
  acquiesced,
  unsafe_silence,
  cancelled,
  aborted,
  unanswered,
};
const char* to_string(SessionEnd e) noexcept;

/// What V_ego currently knows about V_f2's behaviour, from its state stream. Supplied on every call that may end the
/// session, so the safety rule is judged with the facts of that instant.
struct ResponderObservation {
  bool stream_fresh = false;      ///< f2's newest state is younger than Params::state_freshness and not lost
  bool accelerating = false;      ///< a_f2 > tolerance
  bool decelerating = false;      ///< a_f2 < -tolerance
  bool negotiates = false;        ///< f2's newest state shows a stance (VehicleState::negotiates)
  bool granted_to_other = false;  ///< f2's newest state shows its area granted to a vehicle other than the ego
};

/// A request not yet echoed is sent again every request_resend_interval, at most max_request_sends times in all.
inline constexpr Duration request_resend_interval = std::chrono::milliseconds(500);
inline constexpr unsigned max_request_sends = 5;

/// How an incoming response was handled.
enum class ResponseHandling : std::uint8_t {
  accepted = 0,  ///< it ended the session
  unknown,       ///< its request id is not this session's
  wrong_sender,  ///< it did not come from the addressed f2 (or was not addressed to us)
  late,          ///< the session had already ended (window closed or answered): ignored
};
const char* to_string(ResponseHandling h) noexcept;

class RequesterSession {
 public:
  /// @param request the request as sent; request.sent_at starts the feedback window.
  RequesterSession(MergeRequest request, Duration feedback_window);

  /// @brief Handles a response at `now`. Only a response to this request, from request.to, to request.from, while
  /// the window is open counts; everything else is reported and changes nothing.
  ResponseHandling on_response(const MergeResponse& response, Time now);

  /// @brief Reads f2's newest state's echo (version 2): an echo of this request from request.to acknowledges it;
  /// an echoed consent or reject ends the session as that response would. Anything else changes nothing.
  void on_echo(const VehicleState& f2_state, Time now);

  /// @brief Reads f2's implicit answer (Section 3.5.2): accelerating is a reject, decelerating a consent; for a
  /// negotiating f2 only once its state echoed the request as heard, and a deceleration only while f2 grants nobody
  /// else. Call it each step while the session is open.
  void on_observation(const ResponderObservation& observed, Time now);

  /// @return the request to send again at `now` (the same request id, `sent_at` = now; the deadline stays): while
  /// open, not yet echoed, at least request_resend_interval after the last send, and fewer than max_request_sends
  /// sends so far; std::nullopt otherwise.
  std::optional<MergeRequest> resend(Time now);

  /// @return the end of the feedback window while the session is open; std::nullopt after it ended.
  std::optional<Time> next_deadline() const noexcept;

  /// @brief Fires the window's timer if `now` has reached it: acquiesced when f2 is fresh and not accelerating,
  /// unsafe_silence otherwise. No effect before the deadline or after the end.
  void on_deadline(Time now, const ResponderObservation& observed);

  void cancel(Time now);
  void abort(Time now);

  bool ended() const noexcept { return end_.has_value(); }
  std::optional<SessionEnd> end() const noexcept { return end_; }
  Time ended_at() const noexcept { return ended_at_; }
  const MergeRequest& request() const noexcept { return request_; }
  /// The explicit response that ended the session, if one did.
  const std::optional<MergeResponse>& response() const noexcept { return response_; }
  /// The reason of the reject that ended the session, from its response or its echo.
  std::optional<RejectReason> reject_reason() const noexcept { return reject_reason_; }
  /// Whether f2's state echoed this request; whether an echo (not a response) ended the session.
  bool acknowledged() const noexcept { return heard_ || answered_by_echo_; }
  bool answered_by_echo() const noexcept { return answered_by_echo_; }
  unsigned sends() const noexcept { return sends_; }

 private:
  void finish(SessionEnd e, Time now);

  MergeRequest request_;
  Time deadline_;
  std::optional<SessionEnd> end_;
  Time ended_at_{};
  std::optional<MergeResponse> response_;
  std::optional<RejectReason> reject_reason_;
  bool heard_ = false;  ///< f2's state echoed the request as heard (answered without words)
  bool answered_by_echo_ = false;
  Time last_sent_;
  unsigned sends_ = 1;
};

}  // namespace row
