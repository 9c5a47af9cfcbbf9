// V_f2's side: one answer per request, duplicates answered alike, requests to others ignored, one owner at a time.
#include <gtest/gtest.h>

#include "row/model/areas.hpp"
#include "row/protocol/responder.hpp"

namespace row {
namespace {

using std::chrono::seconds;

MergeRequest request(RequestId id, VehicleId from = "ego", VehicleId to = "f2") {
  MergeRequest r;
  r.request_id = id;
  r.from = std::move(from);
  r.to = std::move(to);
  r.target_lane = 2;
  return r;
}

// At 20 m/s each, F(f2,ego) = 20*1 + 400/(2*4.6667) - 400/12 = 29.524 m (Eq 6).
ResponderContext context(double gap_m) {
  ResponderContext c;
  c.own_speed_mps = 20.0;
  c.own_lane = c.own_target_lane = 2;  // the lane request() asks for
  c.requester_speed_mps = 20.0;
  c.gap_to_requester_m = gap_m;
  c.requester_lane = 1;
  return c;
}

TEST(RequestIsSafe, AtTheForbiddenBoundary) {
  const double f = *forbidden_f2(20.0, 20.0, Params{});
  EXPECT_TRUE(request_is_safe(context(f)));
  EXPECT_FALSE(request_is_safe(context(f - 1e-9)));
  ResponderContext unknown = context(50.0);
  unknown.requester_speed_mps.reset();
  EXPECT_FALSE(request_is_safe(unknown));
}

TEST(ResponderEndpoint, RationalConsentsToASafeRequestAndRejectsAnUnsafeOne) {
  Rng rng(1);
  ResponderEndpoint f2("f2", std::make_unique<RationalResponder>());
  auto yes = f2.on_request(request(1), context(40.0), seconds{1}, rng);
  ASSERT_TRUE(yes);
  EXPECT_EQ(yes->decision, Decision::consent);
  EXPECT_EQ(yes->from, "f2");
  EXPECT_EQ(yes->to, "ego");
  EXPECT_EQ(yes->request_id, 1U);
  EXPECT_EQ(yes->sent_at, seconds{1});
  EXPECT_EQ(f2.granted_to(), VehicleId("ego"));

  ResponderEndpoint g2("f2", std::make_unique<RationalResponder>());
  auto no = g2.on_request(request(1), context(10.0), seconds{1}, rng);
  ASSERT_TRUE(no);
  EXPECT_EQ(no->decision, Decision::reject);
  EXPECT_EQ(no->reason, RejectReason::unsafe_gap);
  EXPECT_FALSE(g2.granted_to());
}

TEST(ResponderEndpoint, DuplicateRequestGetsTheSameAnswer) {
  Rng rng(3);
  ResponderEndpoint f2("f2", std::make_unique<ProbabilisticResponder>(0.5));
  std::vector<MergeResponse> first;
  for (RequestId id = 1; id <= 20; ++id) first.push_back(*f2.on_request(request(id), context(40.0), seconds{1}, rng));
  for (RequestId id = 1; id <= 20; ++id) {
    auto again = f2.on_request(request(id), context(40.0), seconds{2}, rng);
    ASSERT_TRUE(again);
    MergeResponse expected = first[id - 1];  // the same answer, stamped with the time it is written again
    expected.sent_at = seconds{2};
    EXPECT_EQ(*again, expected) << "request " << id;
  }
  EXPECT_EQ(f2.stats().duplicates, 20U);
  EXPECT_EQ(f2.stats().answered, 20U);
}

TEST(ResponderEndpoint, RequestToAnotherVehicleIsIgnored) {
  Rng rng(1);
  ResponderEndpoint f2("f2", std::make_unique<RationalResponder>());
  EXPECT_FALSE(f2.on_request(request(1, "ego", "someone_else"), context(40.0), seconds{1}, rng));
  EXPECT_EQ(f2.stats().not_addressed, 1U);
  EXPECT_FALSE(f2.last_answer());
}

// A request with id 0 gets no answer, no draw and no grant, under every policy: a grant with grant_request 0 would
// make every state of the responder fail its own outgoing validation (bad_stance) and so silence it.
TEST(ResponderEndpoint, ARequestWithIdZeroIsIgnoredAndGrantsNothing) {
  std::vector<std::unique_ptr<ResponderPolicy>> policies;
  policies.push_back(std::make_unique<RationalResponder>());
  policies.push_back(std::make_unique<ProbabilisticResponder>(1.0));
  policies.push_back(std::make_unique<HumanLikeResponder>(1.0));
  for (auto& policy : policies) {
    Rng rng(1);
    Rng untouched(1);
    ResponderEndpoint f2("f2", std::move(policy));
    EXPECT_FALSE(f2.on_request(request(0), context(40.0), seconds{1}, rng));
    EXPECT_FALSE(f2.granted_to());
    EXPECT_FALSE(f2.last_answer());
    EXPECT_FALSE(f2.echo(seconds{1}, 0));
    EXPECT_EQ(f2.stats().malformed, 1U);
    EXPECT_EQ(f2.stats().answered, 0U);
    EXPECT_EQ(rng.uniform(), untouched.uniform());
  }
}

TEST(ResponderEndpoint, OneOwnerAtATimeSecondRequesterIsBusy) {
  Rng rng(1);
  ResponderEndpoint f2("f2", std::make_unique<RationalResponder>());
  ASSERT_EQ(f2.on_request(request(1, "a"), context(40.0), seconds{1}, rng)->decision, Decision::consent);
  auto b = f2.on_request(request(1, "b"), context(40.0), seconds{1}, rng);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->decision, Decision::reject);
  EXPECT_EQ(b->reason, RejectReason::busy);
  EXPECT_EQ(f2.stats().busy, 1U);

  MergeStatus done;
  done.vehicle = "a";
  done.phase = MergePhase::completed;
  f2.on_status(done);
  EXPECT_FALSE(f2.granted_to());
  EXPECT_EQ(f2.on_request(request(2, "b"), context(40.0), seconds{2}, rng)->decision, Decision::consent);
}

TEST(ResponderEndpoint, StartedStatusKeepsTheGrant) {
  Rng rng(1);
  ResponderEndpoint f2("f2", std::make_unique<RationalResponder>());
  f2.on_request(request(1, "a"), context(40.0), seconds{1}, rng);
  MergeStatus started;
  started.vehicle = "a";
  started.phase = MergePhase::started;
  f2.on_status(started);
  EXPECT_EQ(f2.granted_to(), VehicleId("a"));
}

TEST(ProbabilisticResponder, ConsentShareFollowsP) {
  for (double p : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    Rng rng(42);
    ProbabilisticResponder policy(p);
    int consents = 0;
    constexpr int kDraws = 20000;
    for (int i = 0; i < kDraws; ++i) consents += policy.answer(request(1), context(40.0), rng) == Answer::consent;
    EXPECT_NEAR(consents / double(kDraws), p, 0.015) << "p = " << p;
  }
}

TEST(ProbabilisticResponder, NeverConsentsToAnUnsafeRequest) {
  Rng rng(42);
  ProbabilisticResponder policy(1.0);
  EXPECT_EQ(policy.answer(request(1), context(5.0), rng), Answer::reject);
  EXPECT_EQ(policy.reject_reason(request(1), context(5.0)), RejectReason::unsafe_gap);
  EXPECT_EQ(policy.reject_reason(request(1), context(50.0)), RejectReason::policy);
}

// docs/protocol.md 3.5: a request fits when its target lane is the responder's lane or the lane it is moving into,
// and the requester is not known to stand in that lane already.
TEST(RequestFitsLanes, TheTargetLaneMustBeTheRespondersAndNotTheRequesters) {
  ResponderContext c = context(40.0);  // own lane 2, requester in lane 1; request() asks for lane 2
  EXPECT_TRUE(request_fits_lanes(request(1), c));
  c.own_lane = c.own_target_lane = 3;
  EXPECT_FALSE(request_fits_lanes(request(1), c));
  c.own_target_lane = 2;  // in lane 3, moving into lane 2
  EXPECT_TRUE(request_fits_lanes(request(1), c));
  c.own_lane = 2;
  c.own_target_lane = 3;  // in lane 2, moving out of it: still there until the move completes
  EXPECT_TRUE(request_fits_lanes(request(1), c));
  c = context(40.0);
  c.requester_lane = 2;  // the requester is in the lane it asks for
  EXPECT_FALSE(request_fits_lanes(request(1), c));
  c.requester_lane.reset();  // never heard: the lanes cannot say no (the gap can, Section 3.5)
  EXPECT_TRUE(request_fits_lanes(request(1), c));
}

TEST(ResponderEndpoint, ARequestForAnotherLaneIsRejectedAsBadRequestAndGrantsNothing) {
  Rng rng(1);
  ResponderEndpoint f2("f2", std::make_unique<RationalResponder>());
  ResponderContext c = context(40.0);  // safe by the gap
  c.own_lane = c.own_target_lane = 1;
  const auto no = f2.on_request(request(1), c, seconds{1}, rng);
  ASSERT_TRUE(no);
  EXPECT_EQ(no->decision, Decision::reject);
  EXPECT_EQ(no->reason, RejectReason::bad_request);
  EXPECT_FALSE(f2.granted_to());
  const auto echo = f2.echo(seconds{1}, 0);
  ASSERT_TRUE(echo);
  EXPECT_EQ(echo->answer, EchoAnswer::reject);
  EXPECT_EQ(echo->reason, RejectReason::bad_request);
}

TEST(ProbabilisticResponder, DrawsAlsoForAMisfitRequestAndRejectsItAsBadRequest) {
  ResponderContext misfit = context(40.0);
  misfit.requester_lane = 2;
  Rng a(5);
  Rng b(5);
  ProbabilisticResponder policy(1.0);
  EXPECT_EQ(policy.answer(request(1), misfit, a), Answer::reject);
  EXPECT_EQ(policy.reject_reason(request(1), misfit), RejectReason::bad_request);
  EXPECT_EQ(policy.answer(request(1), context(40.0), b), Answer::consent);
  EXPECT_EQ(a.uniform(), b.uniform());  // one draw each: the stream does not depend on the lanes
}

TEST(HumanLikeResponder, DoesNotReadTheLanes) {
  ResponderContext misfit = context(40.0);
  misfit.own_lane = misfit.own_target_lane = 0;
  Rng a(9);
  Rng b(9);
  HumanLikeResponder fit(0.5);
  HumanLikeResponder unfit(0.5);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(fit.answer(request(1), context(40.0), a), unfit.answer(request(1), misfit, b));
}

TEST(HumanLikeResponder, NeverSendsAMessage) {
  Rng rng(9);
  ResponderEndpoint f2("f2", std::make_unique<HumanLikeResponder>(0.5));
  int silent_consents = 0;
  for (RequestId id = 1; id <= 200; ++id) {
    EXPECT_FALSE(f2.on_request(request(id, "ego" + std::to_string(id)), context(40.0), seconds{1}, rng));
    ASSERT_TRUE(f2.last_answer());
    EXPECT_TRUE(*f2.last_answer() == Answer::silent_consent || *f2.last_answer() == Answer::silent_reject);
    if (*f2.last_answer() == Answer::silent_consent) {
      ++silent_consents;
      f2.release("ego" + std::to_string(id));
    }
  }
  EXPECT_GT(silent_consents, 60);
  EXPECT_LT(silent_consents, 140);
}

TEST(ResponderEndpoint, SameSeedSameAnswers) {
  auto run = [] {
    Rng rng(77);
    ResponderEndpoint f2("f2", std::make_unique<ProbabilisticResponder>(0.5));
    std::vector<Decision> out;
    for (RequestId id = 1; id <= 50; ++id) out.push_back(f2.on_request(request(id), context(40.0), {}, rng)->decision);
    return out;
  };
  EXPECT_EQ(run(), run());
}

// Version 2: what the state echoes (docs/protocol.md 3.9).

TEST(ResponderEcho, EchoesAnAnswerForOneWindowFromItsHandling) {
  Rng rng(1);
  ResponderEndpoint f2("f2", std::make_unique<RationalResponder>());
  EXPECT_FALSE(f2.echo(seconds{1}, 0));
  f2.on_request(request(4, "a"), context(40.0), seconds{1}, rng);
  const auto e = f2.echo(seconds{1}, 0);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->to, "a");
  EXPECT_EQ(e->request, 4U);
  EXPECT_EQ(e->answer, EchoAnswer::consent);
  EXPECT_TRUE(f2.echo(seconds{4} - std::chrono::nanoseconds{1}, 0));
  EXPECT_FALSE(f2.echo(seconds{4}, 0));
}

TEST(ResponderEcho, ADuplicateStartsTheEchoAgain) {
  Rng rng(1);
  ResponderEndpoint f2("f2", std::make_unique<RationalResponder>());
  f2.on_request(request(4, "a"), context(40.0), seconds{1}, rng);
  f2.on_request(request(4, "a"), context(40.0), seconds{3}, rng);
  EXPECT_TRUE(f2.echo(seconds{5}, 0));
  EXPECT_FALSE(f2.echo(seconds{6}, 0));
}

TEST(ResponderEcho, SeveralAnswersTakeTurnsInTheOrderDecided) {
  Rng rng(1);
  ResponderEndpoint f2("f2", std::make_unique<RationalResponder>());
  f2.on_request(request(1, "a"), context(40.0), seconds{1}, rng);
  f2.on_request(request(1, "b"), context(40.0), seconds{1}, rng);
  const auto first = f2.echo(seconds{1}, 10);
  const auto second = f2.echo(seconds{1}, 11);
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->to, "a");
  EXPECT_EQ(first->answer, EchoAnswer::consent);
  EXPECT_EQ(second->to, "b");
  EXPECT_EQ(second->answer, EchoAnswer::reject);
  EXPECT_EQ(second->reason, RejectReason::busy);
}

TEST(ResponderEcho, ASilentAnswerIsEchoedAsHeardAndItsConsentGrants) {
  Rng rng(1);
  ResponderEndpoint f2("f2", std::make_unique<HumanLikeResponder>(1.0));
  EXPECT_FALSE(f2.on_request(request(3, "a"), context(40.0), seconds{1}, rng));
  EXPECT_EQ(f2.echo(seconds{1}, 0)->answer, EchoAnswer::heard);
  EXPECT_EQ(f2.granted_to(), VehicleId("a"));
  EXPECT_EQ(f2.granted_request(), 3U);
  f2.release("a");
  EXPECT_EQ(f2.granted_request(), 0U);
}

TEST(ResponderEcho, ARequestToAnotherIsNotEchoed) {
  Rng rng(1);
  ResponderEndpoint f2("f2", std::make_unique<RationalResponder>());
  f2.on_request(request(1, "a", "f3"), context(40.0), seconds{1}, rng);
  EXPECT_FALSE(f2.echo(seconds{1}, 0));
}

}  // namespace
}  // namespace row
