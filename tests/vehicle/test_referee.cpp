// The referee: who broke the right-of-way first. Speeds 20 m/s: F(f2,ego) = 29.524 m, F+N = 108.667 m.
//
//   L2   [f2] <-- d --> [ego's place]          traffic ->
//   L1                   [ego]
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "row/model/areas.hpp"
#include "row/vehicle/perception.hpp"
#include "row/vehicle/referee.hpp"

namespace row {
namespace {

using std::chrono::milliseconds;
constexpr double kLength = 5.0;

VehicleState car(const char* id, LaneIndex lane, double x, double v = 20.0, double a = 0.0, LaneIndex target = -1) {
  VehicleState s;
  s.id = id;
  s.lane = lane;
  s.target_lane = target < 0 ? lane : target;
  s.position_m = x;
  s.speed_mps = v;
  s.accel_mps2 = a;
  return s;
}

MergeRequest request(RequestId id) {
  MergeRequest r;
  r.request_id = id;
  r.from = "ego";
  r.to = "f2";
  return r;
}

MergeResponse response(RequestId id, Decision d, const char* from = "f2") {
  MergeResponse r;
  r.request_id = id;
  r.from = from;
  r.to = "ego";
  r.decision = d;
  return r;
}

MergeStatus started(StatusReason why, RequestId id) {
  MergeStatus s;
  s.vehicle = "ego";
  s.phase = MergePhase::started;
  s.reason = why;
  s.request_id = id;
  return s;
}

// The ego's rear is d metres ahead of f2's front.
double f2_at(double d) { return -kLength - d; }

class RefereeTest : public ::testing::Test {
 protected:
  void step(Time t, std::vector<VehicleState> states) { referee_.judge(t, states); }
  Referee referee_{Params{}};
};

TEST_F(RefereeTest, CuttingIntoTheForbiddenAreaIsAViolationAndTheCollisionIsBlamedOnIt) {
  step(milliseconds{0}, {car("ego", 1, 0.0), car("f2", 2, f2_at(20.0))});
  step(milliseconds{100}, {car("ego", 1, 0.0, 20, 0, 2), car("f2", 2, f2_at(20.0))});
  ASSERT_EQ(referee_.violations().size(), 1U);
  EXPECT_EQ(referee_.violations()[0].vehicle, "ego");
  EXPECT_EQ(referee_.violations()[0].against, "f2");
  EXPECT_EQ(referee_.violations()[0].kind, ViolationKind::entered_forbidden_area);
  EXPECT_EQ(referee_.violations()[0].at, milliseconds{100});
  step(milliseconds{200}, {car("ego", 1, 0.0, 20, 0, 2), car("f2", 2, -3.0)});
  ASSERT_EQ(referee_.collisions().size(), 1U);
  EXPECT_EQ(referee_.collisions()[0].collision.rear, "f2");
  EXPECT_EQ(referee_.collisions()[0].collision.front, "ego");
  ASSERT_TRUE(referee_.collisions()[0].first_violation);
  EXPECT_EQ(referee_.collisions()[0].first_violation->vehicle, "ego");
}

TEST_F(RefereeTest, ConsentGrantsTheNegotiableArea) {
  referee_.observe(request(1));
  referee_.observe(response(1, Decision::consent));
  referee_.observe(started(StatusReason::consented, 1));
  step(milliseconds{0}, {car("ego", 1, 0.0), car("f2", 2, f2_at(50.0))});
  step(milliseconds{100}, {car("ego", 1, 0.0, 20, 0, 2), car("f2", 2, f2_at(50.0))});
  EXPECT_TRUE(referee_.violations().empty());
}

TEST_F(RefereeTest, AcquiescenceGrantsTheNegotiableArea) {
  referee_.observe(request(1));
  referee_.observe(started(StatusReason::acquiesced, 1));
  step(milliseconds{0}, {car("ego", 1, 0.0), car("f2", 2, f2_at(50.0))});
  step(milliseconds{100}, {car("ego", 1, 0.0, 20, 0, 2), car("f2", 2, f2_at(50.0))});
  EXPECT_TRUE(referee_.violations().empty());
}

TEST_F(RefereeTest, EnteringTheNegotiableAreaWithoutConsentIsAViolation) {
  referee_.observe(request(1));
  referee_.observe(response(1, Decision::reject));
  referee_.observe(started(StatusReason::consented, 1));  // a lie: f2 said no
  step(milliseconds{0}, {car("ego", 1, 0.0), car("f2", 2, f2_at(50.0))});
  step(milliseconds{100}, {car("ego", 1, 0.0, 20, 0, 2), car("f2", 2, f2_at(50.0))});
  ASSERT_EQ(referee_.violations().size(), 1U);
  EXPECT_EQ(referee_.violations()[0].kind, ViolationKind::entered_negotiable_area);
}

TEST_F(RefereeTest, AConsentInAnotherVehiclesNameGrantsNothing) {
  referee_.observe(request(1));
  referee_.observe(response(1, Decision::consent, "mallory"));
  step(milliseconds{0}, {car("ego", 1, 0.0), car("f2", 2, f2_at(50.0))});
  step(milliseconds{100}, {car("ego", 1, 0.0, 20, 0, 2), car("f2", 2, f2_at(50.0))});
  ASSERT_EQ(referee_.violations().size(), 1U);
  EXPECT_EQ(referee_.violations()[0].kind, ViolationKind::entered_negotiable_area);
}

TEST_F(RefereeTest, F2AcceleratingIntoTheGrantedAreaIsTheFirstViolation) {
  referee_.observe(request(1));
  referee_.observe(response(1, Decision::consent));
  referee_.observe(started(StatusReason::consented, 1));
  step(milliseconds{0}, {car("ego", 1, 0.0), car("f2", 2, f2_at(50.0))});
  step(milliseconds{100}, {car("ego", 1, 0.0, 20, 0, 2), car("f2", 2, f2_at(50.0))});
  step(milliseconds{200}, {car("ego", 1, 2.0, 20, 0, 2), car("f2", 2, f2_at(45.0), 22.0, 2.0)});
  ASSERT_EQ(referee_.violations().size(), 1U);
  EXPECT_EQ(referee_.violations()[0].vehicle, "f2");
  EXPECT_EQ(referee_.violations()[0].kind, ViolationKind::entered_granted_area);
  step(milliseconds{300}, {car("ego", 1, 4.0, 20, 0, 2), car("f2", 2, 0.5, 26.0, 2.0)});
  ASSERT_EQ(referee_.collisions().size(), 1U);
  EXPECT_EQ(referee_.collisions()[0].first_violation->vehicle, "f2");
}

TEST_F(RefereeTest, AcceleratingWithoutClosingInIsNoViolation) {
  referee_.observe(request(1));
  referee_.observe(response(1, Decision::consent));
  step(milliseconds{0}, {car("ego", 2, 0.0), car("f2", 2, f2_at(20.0), 18.0, 1.0)});
  EXPECT_TRUE(referee_.violations().empty());
}

TEST_F(RefereeTest, ACollisionWithoutAnyViolationHasNoBlame) {
  step(milliseconds{0}, {car("a", 2, 0.0), car("b", 2, 4.0)});
  ASSERT_EQ(referee_.collisions().size(), 1U);
  EXPECT_FALSE(referee_.collisions()[0].first_violation);
  step(milliseconds{100}, {car("a", 2, 0.0), car("b", 2, 4.0)});
  EXPECT_EQ(referee_.collisions().size(), 1U);  // reported once
}

TEST_F(RefereeTest, CollisionsNowListsEveryCollisionOfTheLastStepReportedOrNot) {
  step(milliseconds{0}, {car("a", 2, 0.0), car("b", 2, 4.0)});
  ASSERT_EQ(referee_.collisions_now().size(), 1U);
  step(milliseconds{100}, {car("a", 2, 0.0), car("b", 2, 4.0)});
  EXPECT_EQ(referee_.collisions_now().size(), 1U);  // still colliding, though reported once only
  step(milliseconds{200}, {car("a", 2, 0.0), car("b", 2, 5.0)});
  EXPECT_TRUE(referee_.collisions_now().empty());  // exactly one length apart: touching is not a collision
}

// --- Vehicles the run lost (Referee::vehicle_lost): their areas, judged at their last speed ---
//
//   L2   [f2, lost at t = 0.1 s, 20 m/s ->]  <-- d -->  [ego's place]  ...  [l2, lost ->]
//   L1                                                   [ego]
//
// d(ego, f2) = 50 m lies between F(f2,ego) = 29.5 m and F+N = 108.7 m: a live f2 could grant it, a lost one cannot.

VehicleState at(VehicleState s, Time t) {
  s.stamp = t;
  return s;
}

class LostAreaTest : public RefereeTest {
 protected:
  // Both at 20 m/s; the ego moves on by 2 m a step, as f2's phantom does.
  void lose_f2_at(double d) {
    step(milliseconds{0}, {at(car("ego", 1, 0.0), milliseconds{0}), at(car("f2", 2, f2_at(d)), milliseconds{0})});
    step(milliseconds{100},
         {at(car("ego", 1, 2.0), milliseconds{100}), at(car("f2", 2, f2_at(d) + 2.0), milliseconds{100})});
    ASSERT_TRUE(referee_.vehicle_lost("f2"));
  }
  std::size_t lost_area_entries() const {
    std::size_t n = 0;
    for (const auto& v : referee_.violations()) n += v.kind == ViolationKind::entered_lost_area;
    return n;
  }
};

TEST_F(LostAreaTest, StartingAMoveIntoALostF2sNegotiableAreaIsAViolation) {
  lose_f2_at(50.0);
  step(milliseconds{200}, {at(car("ego", 1, 4.0, 20, 0, 2), milliseconds{200})});  // f2 no longer heard
  ASSERT_EQ(referee_.violations().size(), 1U);
  const Violation& v = referee_.violations()[0];
  EXPECT_EQ(v.kind, ViolationKind::entered_lost_area);
  EXPECT_EQ(v.vehicle, "ego");
  EXPECT_EQ(v.against, "f2");
  EXPECT_EQ(v.at, milliseconds{200});
  EXPECT_NE(v.detail.find("d = 50.00 m < 108.67 m"), std::string::npos) << v.detail;  // the phantom kept pace
}

TEST_F(LostAreaTest, AConsentFromBeforeTheLossGrantsNothingToAMoveStartedAfterIt) {
  referee_.observe(request(1));
  referee_.observe(response(1, Decision::consent));
  lose_f2_at(50.0);
  referee_.observe(started(StatusReason::consented, 1));
  step(milliseconds{200}, {at(car("ego", 1, 4.0, 20, 0, 2), milliseconds{200})});
  EXPECT_EQ(lost_area_entries(), 1U);
}

TEST_F(LostAreaTest, StartingBeyondALostF2sNegotiableAreaIsNoViolation) {
  lose_f2_at(120.0);  // > F+N = 108.7 m
  step(milliseconds{200}, {at(car("ego", 1, 4.0, 20, 0, 2), milliseconds{200})});
  step(milliseconds{300}, {at(car("ego", 1, 6.0, 20, 0, 2), milliseconds{300})});
  EXPECT_TRUE(referee_.violations().empty());
}

TEST_F(LostAreaTest, StayingInLaneBesideALostVehicleIsNoViolation) {
  lose_f2_at(10.0);  // well inside F(f2,ego), but the ego does not move over
  for (int k = 2; k < 10; ++k) {
    step(milliseconds{100 * k}, {at(car("ego", 1, 2.0 * k), milliseconds{100 * k})});
  }
  EXPECT_TRUE(referee_.violations().empty());
}

TEST_F(LostAreaTest, AMoveIntoAnotherLaneIsNoViolation) {
  lose_f2_at(10.0);  // f2 was in lane 2; the ego leaves lane 1 for lane 0
  step(milliseconds{200}, {at(car("ego", 1, 4.0, 20, 0, 0), milliseconds{200})});
  EXPECT_TRUE(referee_.violations().empty());
}

TEST_F(LostAreaTest, TheLostVehicleIsTakenToGoOnAtItsLastSpeed) {
  // f2 was 5 m/s faster than the ego and 5 m beyond F+N when it was lost: two seconds later its phantom has closed
  // 10 m, so a move that starts then enters its area; a phantom left where it was last heard would be 15 m behind.
  const Params p;
  const double fn = *negotiable_boundary_f2(20.0, 25.0, p);
  step(milliseconds{0},
       {at(car("ego", 1, 0.0), milliseconds{0}), at(car("f2", 2, f2_at(fn + 5.0), 25.0), milliseconds{0})});
  ASSERT_TRUE(referee_.vehicle_lost("f2"));
  step(milliseconds{1000}, {at(car("ego", 1, 20.0), milliseconds{1000})});
  EXPECT_TRUE(referee_.violations().empty());  // not moving over
  step(milliseconds{2000}, {at(car("ego", 1, 40.0, 20, 0, 2), milliseconds{2000})});
  ASSERT_EQ(lost_area_entries(), 1U);
  char expected[64];
  std::snprintf(expected, sizeof expected, "d = %.2f m < %.2f m", fn - 5.0, fn);
  EXPECT_NE(referee_.violations()[0].detail.find(expected), std::string::npos) << referee_.violations()[0].detail;
}

TEST_F(LostAreaTest, AMoveInProgressMayGoOnOutsideTheLostF2sForbiddenAreaButNotInsideIt) {
  // Granted by a live f2 at 50 m; f2 is lost during the move. Outside F(f2,ego) the move goes on unflagged (the
  // grant was given while its owner was there, Section 6.2.1 ii); the ego then slows to 14 m/s, and once the
  // phantom, still at 20 m/s, is within F(f2,ego), going on with the move is a violation.
  const Params p;
  const double f = *forbidden_f2(14.0, 20.0, p);
  referee_.observe(request(1));
  referee_.observe(response(1, Decision::consent));
  referee_.observe(started(StatusReason::consented, 1));
  step(milliseconds{0}, {at(car("ego", 1, 0.0), milliseconds{0}), at(car("f2", 2, f2_at(50.0)), milliseconds{0})});
  step(milliseconds{100},
       {at(car("ego", 1, 2.0, 20, 0, 2), milliseconds{100}), at(car("f2", 2, f2_at(50.0) + 2.0), milliseconds{100})});
  ASSERT_TRUE(referee_.violations().empty());
  ASSERT_TRUE(referee_.vehicle_lost("f2"));
  step(milliseconds{200}, {at(car("ego", 1, 4.0, 20, 0, 2), milliseconds{200})});
  EXPECT_TRUE(referee_.violations().empty());
  // At t the phantom is at f2_at(50) + 2 + 20 (t - 0.1): d(ego, phantom) = x_ego + 48 - 20 (t - 0.1).
  step(milliseconds{1100}, {at(car("ego", 1, f + 5.0 - 28.0, 14, 0, 2), milliseconds{1100})});  // d = F + 5
  EXPECT_TRUE(referee_.violations().empty());
  step(milliseconds{2100}, {at(car("ego", 1, f - 5.0 - 8.0, 14, 0, 2), milliseconds{2100})});  // d = F - 5
  ASSERT_EQ(referee_.violations().size(), 1U);
  EXPECT_EQ(referee_.violations()[0].kind, ViolationKind::entered_lost_area);
  EXPECT_NE(referee_.violations()[0].detail.find("during the move"), std::string::npos);
}

TEST_F(LostAreaTest, StartingAMoveIntoALostLeadersForbiddenAreaIsAViolation) {
  // l2, lost, ahead of the ego's front in the target lane by half of F(l2,ego).
  const Params p;
  const double f = *forbidden_l2(20.0, 20.0, p);
  step(milliseconds{0}, {at(car("ego", 1, 0.0), milliseconds{0}), at(car("l2", 2, f / 2 + kLength), milliseconds{0})});
  ASSERT_TRUE(referee_.vehicle_lost("l2"));
  step(milliseconds{100}, {at(car("ego", 1, 2.0, 20, 0, 2), milliseconds{100})});
  ASSERT_EQ(referee_.violations().size(), 1U);
  EXPECT_EQ(referee_.violations()[0].kind, ViolationKind::entered_lost_area);
  EXPECT_EQ(referee_.violations()[0].against, "l2");
}

TEST_F(LostAreaTest, ALiveFollowerBetweenTheEgoAndTheLostOneIsTheF2ThatCounts) {
  // The ego's f2 is a live vehicle far enough behind for a direct merge; the lost one is behind that f2.
  step(milliseconds{0}, {at(car("ego", 1, 0.0), milliseconds{0}), at(car("f2", 2, f2_at(115.0)), milliseconds{0}),
                         at(car("x", 2, f2_at(115.0) - 10.0), milliseconds{0})});
  ASSERT_TRUE(referee_.vehicle_lost("x"));
  step(milliseconds{100},
       {at(car("ego", 1, 2.0, 20, 0, 2), milliseconds{100}), at(car("f2", 2, f2_at(115.0) + 2.0), milliseconds{100})});
  EXPECT_TRUE(referee_.violations().empty());
}

TEST_F(LostAreaTest, ALostVehicleDoesNotComeBack) {
  // A late state of the lost f2, right beside the ego, is neither a collision nor an area: it is ignored.
  lose_f2_at(120.0);
  step(milliseconds{200},
       {at(car("ego", 1, 4.0, 20, 0, 2), milliseconds{200}), at(car("f2", 1, 3.0), milliseconds{200})});
  EXPECT_TRUE(referee_.collisions_now().empty());
  EXPECT_TRUE(referee_.violations().empty());
  EXPECT_EQ(referee_.lost_states().at("f2").position_m, f2_at(120.0) + 2.0);  // its last state as judged
  EXPECT_FALSE(referee_.vehicle_lost("nobody"));
}

// --- Two states of one vehicle in one judge(): never a collision with itself ---

TEST_F(RefereeTest, TwoStatesOfOneVehicleAreNoCollisionAndTheNewerIsJudged) {
  // t4's state of the step before came late and is judged beside its newer one (the fleet's observer used to
  // release it so, after dropping t4 as lost: docs/deployment.md). 2 m apart, one lane: "t4 ran into t4".
  step(milliseconds{100}, {at(car("t4", 2, 0.0), milliseconds{100}), at(car("a", 2, 50.0), milliseconds{100})});
  step(milliseconds{200}, {at(car("t4", 2, 0.0), milliseconds{100}), at(car("a", 2, 52.0), milliseconds{200}),
                           at(car("t4", 2, 2.0), milliseconds{200})});
  EXPECT_TRUE(referee_.collisions_now().empty());
  EXPECT_TRUE(referee_.collisions().empty());
  // The newer state stood: a vehicle 4 m ahead of it (but 6 m ahead of the older one) collides with it.
  step(milliseconds{300}, {at(car("t4", 2, 4.0), milliseconds{300}), at(car("b", 2, 8.5), milliseconds{300}),
                           at(car("t4", 2, 2.0), milliseconds{200})});
  ASSERT_EQ(referee_.collisions().size(), 1U);
  EXPECT_EQ(referee_.collisions()[0].collision.rear, "t4");
  EXPECT_EQ(referee_.collisions()[0].collision.front, "b");
}

TEST(FindCollisions, TwoStatesOfOneIdAreNoPair) {
  EXPECT_TRUE(find_collisions({car("t4", 2, 0.0), car("t4", 2, 2.0)}, {}, Params{}).empty());
}

// find_collisions sweeps the states in position order; what it finds, and in what order, is the plain definition:
// every pair i < j of `states` less than a length apart that shares a lane.
TEST(FindCollisions, SweepFindsWhatThePairwiseDefinitionFindsInTheSameOrder) {
  const Params p;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> where(0.0, 60.0);
  std::uniform_int_distribution<int> lane(1, 3);
  for (int round = 0; round < 200; ++round) {
    std::vector<VehicleState> states;
    for (int i = 0; i < 12; ++i) {
      const LaneIndex l = lane(rng);
      const LaneIndex target = (i % 4 == 0) ? static_cast<LaneIndex>(l == 3 ? 2 : l + 1) : l;
      states.push_back(car(("v" + std::to_string(i)).c_str(), l, std::floor(where(rng)), 20.0, 0.0, target));
    }
    std::vector<Collision> expected;
    for (std::size_t i = 0; i < states.size(); ++i) {
      for (std::size_t j = i + 1; j < states.size(); ++j) {
        const VehicleState& a = states[i];
        const VehicleState& b = states[j];
        if (std::abs(a.position_m - b.position_m) >= p.vehicle_length_m) continue;
        if (!occupies_lane(a, b.lane) && !occupies_lane(a, b.target_lane) && !occupies_lane(b, a.lane)) continue;
        const bool a_behind = a.position_m < b.position_m || (a.position_m == b.position_m && a.id < b.id);
        expected.push_back(a_behind ? Collision{a.id, b.id, {}} : Collision{b.id, a.id, {}});
      }
    }
    const auto found = find_collisions(states, {}, p);
    ASSERT_EQ(found.size(), expected.size()) << "round " << round;
    for (std::size_t k = 0; k < found.size(); ++k) {
      EXPECT_EQ(found[k].rear, expected[k].rear) << "round " << round << ", collision " << k;
      EXPECT_EQ(found[k].front, expected[k].front) << "round " << round << ", collision " << k;
    }
  }
}

}  // namespace
}  // namespace row
