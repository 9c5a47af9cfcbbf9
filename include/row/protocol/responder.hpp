#pragma once
/// @file
/// @brief V_f2's side of the negotiation: policies that decide, and the endpoint that answers, with no I/O.
///
/// The endpoint gives each request (requester id, request id) exactly one answer and repeats that answer for a
/// duplicate; it ignores requests addressed to other vehicles; while it has granted its negotiable area to one
/// vehicle it rejects others as `busy` (principle 2: one owner at a time).

#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "row/model/params.hpp"
#include "row/model/random.hpp"
#include "row/protocol/messages.hpp"

namespace row {

/// A responder's answer. The silent ones send no message: the responder shows them by its motion (Section 3.5.2).
enum class Answer : std::uint8_t {
  consent = 0,     ///< explicit consent (V2V)
  reject,          ///< explicit reject (V2V)
  silent_consent,  ///< no message; keeps speed or decelerates
  silent_reject,   ///< no message; accelerates
};
const char* to_string(Answer a) noexcept;

/// What the responder perceives when it decides.
struct ResponderContext {
  double own_speed_mps = 0.0;
  LaneIndex own_lane = 0;                     ///< the responder's lane (its origin lane during a lateral move)
  LaneIndex own_target_lane = 0;              ///< == own_lane unless the responder is changing lanes
  std::optional<double> requester_speed_mps;  ///< unknown when the requester's state was not received
  std::optional<double> gap_to_requester_m;   ///< d(ego, f2) as f2 sees it
  std::optional<LaneIndex> requester_lane;    ///< the lane of the requester's newest state, when one was received
  Params params;
};

class ResponderPolicy {
 public:
  virtual ~ResponderPolicy() = default;
  /// @return the answer to `request`; may draw from `rng`.
  virtual Answer answer(const MergeRequest& request, const ResponderContext& context, Rng& rng) = 0;
  /// The reason sent with an explicit reject from this policy.
  virtual RejectReason reject_reason(const MergeRequest& request, const ResponderContext& context) const;
  virtual const char* name() const noexcept = 0;
};

/// @return true when the requester is known to be outside the responder's forbidden area, F(f2, ego) (Eq 6).
bool request_is_safe(const ResponderContext& context) noexcept;

/// @return true when the responder can take `request`: its `target_lane` is a lane the responder occupies (`own_lane`,
/// or `own_target_lane`), and the requester is not known to be in that lane already (docs/protocol.md 3.5).
bool request_fits_lanes(const MergeRequest& request, const ResponderContext& context) noexcept;

/// A rational automated vehicle: consents exactly when the request fits its lanes and is safe for it; rejects
/// otherwise (bad_request when it does not fit the lanes, else unsafe_gap).
class RationalResponder final : public ResponderPolicy {
 public:
  Answer answer(const MergeRequest& request, const ResponderContext& context, Rng& rng) override;
  const char* name() const noexcept override { return "rational"; }
};

/// An automated vehicle that consents to a safe request with probability p (seeded) and rejects otherwise.
class ProbabilisticResponder final : public ResponderPolicy {
 public:
  explicit ProbabilisticResponder(double consent_probability) : p_(consent_probability) {}
  Answer answer(const MergeRequest& request, const ResponderContext& context, Rng& rng) override;
  const char* name() const noexcept override { return "probabilistic"; }
  double consent_probability() const noexcept { return p_; }

 private:
  double p_;
};

/// A human-like driver: never sends a message. Consents (keeps speed or decelerates) with probability p, otherwise
/// rejects by accelerating.
class HumanLikeResponder final : public ResponderPolicy {
 public:
  explicit HumanLikeResponder(double consent_probability) : p_(consent_probability) {}
  Answer answer(const MergeRequest& request, const ResponderContext& context, Rng& rng) override;
  const char* name() const noexcept override { return "human"; }

 private:
  double p_;
};

/// What a responder's state says of one answer it gave (VehicleState echo_*, docs/protocol.md 3.9).
struct AnswerEcho {
  VehicleId to;           ///< the requester
  RequestId request = 0;  ///< its request
  EchoAnswer answer = EchoAnswer::heard;
  RejectReason reason = RejectReason::none;
};

/// @return how a state echoes `answer`: heard for the silent ones.
EchoAnswer echo_of(Answer answer) noexcept;

/// Counters of the responder endpoint.
struct ResponderStats {
  std::uint64_t answered = 0;
  std::uint64_t duplicates = 0;     ///< requests seen before, answered again with the same answer
  std::uint64_t not_addressed = 0;  ///< requests to another vehicle, ignored
  std::uint64_t malformed = 0;      ///< requests with request_id 0 (no request), ignored
  std::uint64_t busy = 0;           ///< rejected because the area was granted to another vehicle
};

class ResponderEndpoint {
 public:
  ResponderEndpoint(VehicleId self, std::unique_ptr<ResponderPolicy> policy);

  /// @brief Handles a request at `now`.
  /// @return the response to send, if the answer is explicit; std::nullopt for a silent answer or an ignored request.
  /// The decision itself is available as last_answer().
  std::optional<MergeResponse> on_request(const MergeRequest& request, const ResponderContext& context, Time now,
                                          Rng& rng);

  /// The merging vehicle reported an end (completed, returned, aborted): the grant it held is released.
  void on_status(const MergeStatus& status);
  /// Releases the grant of `vehicle` (it was lost, or its window of use ran out).
  void release(const VehicleId& vehicle);

  /// The vehicle that holds this responder's negotiable area now, if any.
  const std::optional<VehicleId>& granted_to() const noexcept { return granted_to_; }
  /// The request the holder was granted the area for; 0 when nobody holds it.
  RequestId granted_request() const noexcept { return granted_request_; }
  /// @brief The answer a state written at `now` echoes: of the answers whose request was handled (first or again)
  /// less than one feedback window before `now`, the one at position `turn` modulo their number, in the order they
  /// were first decided; std::nullopt when there is none. Answers older than that are forgotten here (not in the
  /// duplicate store).
  std::optional<AnswerEcho> echo(Time now, std::uint64_t turn);
  /// The answer given to the newest (not ignored) request.
  std::optional<Answer> last_answer() const noexcept { return last_answer_; }
  const ResponderStats& stats() const noexcept { return stats_; }
  const ResponderPolicy& policy() const noexcept { return *policy_; }

 private:
  VehicleId self_;
  std::unique_ptr<ResponderPolicy> policy_;
  std::map<std::pair<VehicleId, RequestId>, std::pair<Answer, std::optional<MergeResponse>>> answered_;
  void echo_until(const std::pair<VehicleId, RequestId>& key, Time until);

  std::optional<VehicleId> granted_to_;
  RequestId granted_request_ = 0;
  std::optional<Answer> last_answer_;
  /// The answers to echo, oldest decision first, each with the end of its echo.
  std::vector<std::pair<std::pair<VehicleId, RequestId>, Time>> echoing_;
  ResponderStats stats_;
};

}  // namespace row
