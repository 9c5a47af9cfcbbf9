// The referee: who broke the right-of-way first. Speeds 20 m/s: F(f2,ego) = 29.524 m, F+N = 108.667 m.
//
//   L2   [f2] <-- d --> [ego's place]          traffic ->
//   L1                   [ego]
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "row/core/perception.hpp"
#include "row/core/referee.hpp"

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
  EXPECT_TRUE(referee_.collisions_now().empty());   // exactly one length apart: touching is not a collision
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
