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
                 SessionEnd::cancelled, SessionEnd::aborted}) {
    EXPECT_STRNE(to_string(e), "unknown");
  }
}

}  // namespace
}  // namespace row
