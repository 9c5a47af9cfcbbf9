// The merging side of one negotiation: the feedback window at its boundary, responses that do not count, and the
// safety rule for silence (Section 3.5.2).
#include <gtest/gtest.h>

#include "row/protocol/requester.hpp"

namespace row {
namespace {

using std::chrono::milliseconds;
using std::chrono::nanoseconds;
using std::chrono::seconds;

constexpr Time kSent = seconds{10};
constexpr Duration kWindow = seconds{3};

MergeRequest request() {
  MergeRequest r;
  r.request_id = 7;
  r.from = "ego";
  r.to = "f2";
  r.target_lane = 2;
  r.sent_at = kSent;
  return r;
}

MergeResponse response(Decision d, RequestId id = 7, VehicleId from = "f2", VehicleId to = "ego") {
  MergeResponse r;
  r.request_id = id;
  r.from = std::move(from);
  r.to = std::move(to);
  r.decision = d;
  return r;
}

constexpr ResponderObservation kAliveSteady{true, false, false};
constexpr ResponderObservation kStale{false, false, false};
constexpr ResponderObservation kAccelerating{true, true, false};
constexpr ResponderObservation kDecelerating{true, false, true};

TEST(RequesterSession, DeadlineIsSentAtPlusWindow) {
  RequesterSession s(request(), kWindow);
  ASSERT_TRUE(s.next_deadline().has_value());
  EXPECT_EQ(*s.next_deadline(), seconds{13});
}

TEST(RequesterSession, WindowStillOpenAt2999ms) {
  RequesterSession s(request(), kWindow);
  s.on_deadline(kSent + milliseconds{2999}, kAliveSteady);
  EXPECT_FALSE(s.ended());
}

TEST(RequesterSession, SilenceIsAcquiescenceExactlyAt3000ms) {
  RequesterSession s(request(), kWindow);
  s.on_deadline(kSent + milliseconds{3000}, kAliveSteady);
  ASSERT_TRUE(s.ended());
  EXPECT_EQ(*s.end(), SessionEnd::acquiesced);
  EXPECT_EQ(s.ended_at(), kSent + kWindow);
  EXPECT_FALSE(s.next_deadline().has_value());
}

TEST(RequesterSession, ResponseOneNanosecondBeforeTheDeadlineCounts) {
  RequesterSession s(request(), kWindow);
  EXPECT_EQ(s.on_response(response(Decision::consent), kSent + kWindow - nanoseconds{1}), ResponseHandling::accepted);
  EXPECT_EQ(*s.end(), SessionEnd::consented);
}

TEST(RequesterSession, ResponseAtTheDeadlineIsLate) {
  RequesterSession s(request(), kWindow);
  EXPECT_EQ(s.on_response(response(Decision::consent), kSent + kWindow), ResponseHandling::late);
  EXPECT_FALSE(s.ended());
  s.on_deadline(kSent + kWindow, kAliveSteady);
  EXPECT_EQ(*s.end(), SessionEnd::acquiesced);
}

TEST(RequesterSession, RejectEndsTheSession) {
  RequesterSession s(request(), kWindow);
  EXPECT_EQ(s.on_response(response(Decision::reject), kSent + seconds{1}), ResponseHandling::accepted);
  EXPECT_EQ(*s.end(), SessionEnd::rejected);
  ASSERT_TRUE(s.response().has_value());
  EXPECT_EQ(s.response()->decision, Decision::reject);
}

TEST(RequesterSession, SecondResponseAfterTheFirstIsLateAndChangesNothing) {
  RequesterSession s(request(), kWindow);
  s.on_response(response(Decision::consent), kSent + seconds{1});
  EXPECT_EQ(s.on_response(response(Decision::reject), kSent + seconds{2}), ResponseHandling::late);
  EXPECT_EQ(*s.end(), SessionEnd::consented);
}

TEST(RequesterSession, ResponseToAnotherRequestIsUnknown) {
  RequesterSession s(request(), kWindow);
  EXPECT_EQ(s.on_response(response(Decision::consent, 8), kSent + seconds{1}), ResponseHandling::unknown);
  EXPECT_FALSE(s.ended());
}

TEST(RequesterSession, ResponseInAnotherVehiclesNameIsRefused) {
  RequesterSession s(request(), kWindow);
  EXPECT_EQ(s.on_response(response(Decision::consent, 7, "liar"), kSent + seconds{1}), ResponseHandling::wrong_sender);
  EXPECT_EQ(s.on_response(response(Decision::consent, 7, "f2", "other"), kSent + seconds{1}),
            ResponseHandling::wrong_sender);
  EXPECT_FALSE(s.ended());
}

TEST(RequesterSession, SafetyRuleSilenceFromAStaleStreamIsUnsafe) {
  RequesterSession s(request(), kWindow);
  s.on_deadline(kSent + kWindow, kStale);
  EXPECT_EQ(*s.end(), SessionEnd::unsafe_silence);
}

TEST(RequesterSession, SafetyRuleSilenceFromAnAcceleratingF2IsUnsafe) {
  RequesterSession s(request(), kWindow);
  // Observations are not applied here (none were fed); at the deadline f2 is seen accelerating.
  s.on_deadline(kSent + kWindow, kAccelerating);
  EXPECT_EQ(*s.end(), SessionEnd::unsafe_silence);
}

TEST(RequesterSession, ImplicitRejectWhenF2Accelerates) {
  RequesterSession s(request(), kWindow);
  s.on_observation(kAccelerating, kSent + seconds{1});
  EXPECT_EQ(*s.end(), SessionEnd::rejected);
}

TEST(RequesterSession, ImplicitConsentWhenF2Decelerates) {
  RequesterSession s(request(), kWindow);
  s.on_observation(kDecelerating, kSent + seconds{1});
  EXPECT_EQ(*s.end(), SessionEnd::consented);
}

TEST(RequesterSession, ImplicitSignalsFromAStaleStreamAreNotRead) {
  RequesterSession s(request(), kWindow);
  s.on_observation(ResponderObservation{false, false, true}, kSent + seconds{1});
  EXPECT_FALSE(s.ended());
}

TEST(RequesterSession, CancelAndAbortAreFinal) {
  RequesterSession a(request(), kWindow);
  a.cancel(kSent + seconds{1});
  EXPECT_EQ(*a.end(), SessionEnd::cancelled);
  a.abort(kSent + seconds{2});
  EXPECT_EQ(*a.end(), SessionEnd::cancelled);
  RequesterSession b(request(), kWindow);
  b.abort(kSent + seconds{1});
  EXPECT_EQ(*b.end(), SessionEnd::aborted);
  b.on_deadline(kSent + kWindow, kAliveSteady);
  EXPECT_EQ(*b.end(), SessionEnd::aborted);
}

TEST(RequesterSession, EveryEndHasAName) {
  for (auto e : {SessionEnd::consented, SessionEnd::rejected, SessionEnd::acquiesced, SessionEnd::unsafe_silence,
                 SessionEnd::cancelled, SessionEnd::aborted, SessionEnd::unanswered}) {
    EXPECT_STRNE(to_string(e), "unknown");
  }
}

// Version 2: the echo of f2's state (docs/protocol.md 2.2, steps 5-8; 3.9).

VehicleState f2_echoing(EchoAnswer answer, RequestId id = 7, VehicleId to = "ego") {
  VehicleState f2;
  f2.id = "f2";
  f2.negotiates = true;
  f2.echo_to = std::move(to);
  f2.echo_request = id;
  f2.echo_answer = answer;
  if (answer == EchoAnswer::reject) f2.echo_reason = RejectReason::busy;
  return f2;
}

constexpr ResponderObservation kNegotiatingSteady{true, false, false, true, false};
constexpr ResponderObservation kNegotiatingDecelerating{true, false, true, true, false};
constexpr ResponderObservation kNegotiatingAccelerating{true, true, false, true, false};
constexpr ResponderObservation kGrantingAnotherDecelerating{true, false, true, true, true};

TEST(RequesterSessionV2, AnEchoedConsentIsTheLostResponse) {
  RequesterSession s(request(), kWindow);
  s.on_echo(f2_echoing(EchoAnswer::consent), kSent + milliseconds{200});
  ASSERT_TRUE(s.ended());
  EXPECT_EQ(*s.end(), SessionEnd::consented);
  EXPECT_TRUE(s.answered_by_echo());
  EXPECT_EQ(s.on_response(response(Decision::consent), kSent + milliseconds{300}), ResponseHandling::late);
}

TEST(RequesterSessionV2, AnEchoedRejectKeepsItsReason) {
  RequesterSession s(request(), kWindow);
  s.on_echo(f2_echoing(EchoAnswer::reject), kSent + milliseconds{200});
  EXPECT_EQ(*s.end(), SessionEnd::rejected);
  EXPECT_EQ(s.reject_reason(), RejectReason::busy);
}

TEST(RequesterSessionV2, AnEchoOfAnotherRequestOrRequesterOrSenderChangesNothing) {
  RequesterSession s(request(), kWindow);
  s.on_echo(f2_echoing(EchoAnswer::consent, 8), kSent + milliseconds{200});
  s.on_echo(f2_echoing(EchoAnswer::consent, 7, "car9"), kSent + milliseconds{200});
  VehicleState other = f2_echoing(EchoAnswer::consent);
  other.id = "f3";
  s.on_echo(other, kSent + milliseconds{200});
  VehicleState legacy = f2_echoing(EchoAnswer::consent);
  legacy.negotiates = false;
  s.on_echo(legacy, kSent + milliseconds{200});
  EXPECT_FALSE(s.ended());
  EXPECT_FALSE(s.acknowledged());
}

TEST(RequesterSessionV2, AnEchoAtTheDeadlineIsLate) {
  RequesterSession s(request(), kWindow);
  s.on_echo(f2_echoing(EchoAnswer::consent), kSent + kWindow - nanoseconds{1});
  EXPECT_EQ(*s.end(), SessionEnd::consented);
  RequesterSession late(request(), kWindow);
  late.on_echo(f2_echoing(EchoAnswer::consent), kSent + kWindow);
  EXPECT_FALSE(late.ended());
}

TEST(RequesterSessionV2, SilenceOfANegotiatingF2ThatNeverEchoedIsUnanswered) {
  RequesterSession s(request(), kWindow);
  s.on_deadline(kSent + kWindow, kNegotiatingSteady);
  EXPECT_EQ(*s.end(), SessionEnd::unanswered);
}

TEST(RequesterSessionV2, SilenceAfterHeardIsAcquiescence) {
  RequesterSession s(request(), kWindow);
  s.on_echo(f2_echoing(EchoAnswer::heard), kSent + milliseconds{200});
  EXPECT_TRUE(s.acknowledged());
  EXPECT_FALSE(s.ended());
  s.on_deadline(kSent + kWindow, kNegotiatingSteady);
  EXPECT_EQ(*s.end(), SessionEnd::acquiesced);
}

TEST(RequesterSessionV2, SilenceWhileF2GrantsAnotherIsUnsafe) {
  RequesterSession s(request(), kWindow);
  s.on_echo(f2_echoing(EchoAnswer::heard), kSent + milliseconds{200});
  s.on_deadline(kSent + kWindow, ResponderObservation{true, false, false, true, true});
  EXPECT_EQ(*s.end(), SessionEnd::unsafe_silence);
}

TEST(RequesterSessionV2, MotionIsNoAnswerBeforeTheRequestIsHeard) {
  RequesterSession s(request(), kWindow);
  s.on_observation(kNegotiatingDecelerating, kSent + milliseconds{100});
  s.on_observation(kNegotiatingAccelerating, kSent + milliseconds{100});
  EXPECT_FALSE(s.ended());
  s.on_echo(f2_echoing(EchoAnswer::heard), kSent + milliseconds{200});
  s.on_observation(kNegotiatingAccelerating, kSent + milliseconds{200});
  EXPECT_EQ(*s.end(), SessionEnd::rejected);
}

TEST(RequesterSessionV2, DecelerationIsNoConsentWhileF2GrantsAnother) {
  RequesterSession s(request(), kWindow);
  s.on_echo(f2_echoing(EchoAnswer::heard), kSent + milliseconds{200});
  s.on_observation(kGrantingAnotherDecelerating, kSent + milliseconds{200});
  EXPECT_FALSE(s.ended());
  s.on_observation(kNegotiatingDecelerating, kSent + milliseconds{300});
  EXPECT_EQ(*s.end(), SessionEnd::consented);
}

TEST(RequesterSessionV2, AnUnechoedRequestIsSentAgainEveryHalfSecondAtMostFiveTimesInAll) {
  RequesterSession s(request(), kWindow);
  EXPECT_FALSE(s.resend(kSent + request_resend_interval - nanoseconds{1}));
  for (unsigned k = 1; k < max_request_sends; ++k) {
    const auto again = s.resend(kSent + k * request_resend_interval);
    ASSERT_TRUE(again) << k;
    MergeRequest expected = request();  // the same request, stamped with the step that sends it again
    expected.sent_at = kSent + k * request_resend_interval;
    EXPECT_EQ(*again, expected);
    EXPECT_EQ(s.next_deadline(), kSent + kWindow);
    EXPECT_FALSE(s.resend(kSent + k * request_resend_interval + milliseconds{100}));
  }
  EXPECT_EQ(s.sends(), max_request_sends);
  EXPECT_FALSE(s.resend(kSent + seconds{2} + milliseconds{900}));
}

TEST(RequesterSessionV2, AnEchoedRequestIsNotSentAgain) {
  RequesterSession s(request(), kWindow);
  s.on_echo(f2_echoing(EchoAnswer::heard), kSent + milliseconds{200});
  EXPECT_FALSE(s.resend(kSent + seconds{1}));
}

TEST(RequesterSessionV2, NoResendAtOrAfterTheDeadline) {
  RequesterSession s(request(), kWindow);
  for (int k = 1; k <= 3; ++k) ASSERT_TRUE(s.resend(kSent + k * request_resend_interval));
  EXPECT_FALSE(s.resend(kSent + kWindow));
}

TEST(RequesterSessionV2, ANonNegotiatingF2KeepsVersionOnesRules) {
  RequesterSession s(request(), kWindow);
  s.on_observation(kDecelerating, kSent + milliseconds{100});
  EXPECT_EQ(*s.end(), SessionEnd::consented);
  RequesterSession quiet(request(), kWindow);
  quiet.on_deadline(kSent + kWindow, kAliveSteady);
  EXPECT_EQ(*quiet.end(), SessionEnd::acquiesced);
}

}  // namespace
}  // namespace row
