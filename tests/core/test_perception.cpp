/// @file
/// @brief Perception: who l1, f1, l2, f2 are (Fig 2), the gaps the rules judge, and when a peer's stream is fresh.
///
/// Positions are of the front bumper (messages.hpp); every vehicle is 5 m long.

#include "row/core/perception.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>

namespace row {
namespace {

constexpr double kTolerance = 1e-9;
const Params kParams{};

constexpr LaneIndex kL0 = 0;
constexpr LaneIndex kOrigin = 1;  // L1
constexpr LaneIndex kTarget = 2;  // L2

VehicleState vehicle(const std::string& id, double position_m, LaneIndex lane, double speed_mps = 20.0,
                     double accel_mps2 = 0.0) {
  VehicleState v;
  v.id = id;
  v.position_m = position_m;
  v.lane = lane;
  v.target_lane = lane;
  v.speed_mps = speed_mps;
  v.accel_mps2 = accel_mps2;
  return v;
}

VehicleState moving(const std::string& id, double position_m, LaneIndex lane, LaneIndex target_lane) {
  VehicleState v = vehicle(id, position_m, lane);
  v.target_lane = target_lane;
  v.lateral_progress = 0.5;
  return v;
}

void add(Perception& p, const VehicleState& v, bool lost = false) { p[v.id] = Perceived{v, lost}; }

const char* id_of(const Perceived* p) { return p ? p->state.id.c_str() : "(none)"; }

/// The scene of Fig 2 with a second vehicle beyond each neighbour:
///
/// @verbatim
///   position:   0    10        35  40   50  55      70  80      110 120
///   L2 target [f2_far]            [f2]           [l2]          [l2_far]
///   L1 origin      [f1_far]   [f1]    [ego]          [l1]          [l1_far]
///   L0                                      [side]
/// @endverbatim
Perception fig2_scene() {
  Perception p;
  add(p, vehicle("ego", 50.0, kOrigin));  // the ego's own entry must be ignored
  add(p, vehicle("f1_far", 10.0, kOrigin));
  add(p, vehicle("f1", 35.0, kOrigin));
  add(p, vehicle("l1", 80.0, kOrigin));
  add(p, vehicle("l1_far", 120.0, kOrigin));
  add(p, vehicle("f2_far", 0.0, kTarget));
  add(p, vehicle("f2", 40.0, kTarget));
  add(p, vehicle("l2", 70.0, kTarget));
  add(p, vehicle("l2_far", 110.0, kTarget));
  add(p, vehicle("side", 55.0, kL0));
  return p;
}

const VehicleState kEgo = vehicle("ego", 50.0, kOrigin);

// --- find_neighbours ----------------------------------------------------------------------------------------------

TEST(FindNeighbours, NearestInEachLaneAndDirection) {
  const Perception p = fig2_scene();
  const Neighbours n = find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m);
  EXPECT_STREQ(id_of(n.l1), "l1");
  EXPECT_STREQ(id_of(n.f1), "f1");
  EXPECT_STREQ(id_of(n.l2), "l2");
  EXPECT_STREQ(id_of(n.f2), "f2");
  // The pointers point into the Perception.
  EXPECT_EQ(n.l1, &p.at("l1"));
  EXPECT_EQ(n.f2, &p.at("f2"));
}

TEST(FindNeighbours, EmptyRoad) {
  const Perception p;
  const Neighbours n = find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m);
  EXPECT_EQ(n.l1, nullptr);
  EXPECT_EQ(n.f1, nullptr);
  EXPECT_EQ(n.l2, nullptr);
  EXPECT_EQ(n.f2, nullptr);
}

TEST(FindNeighbours, OnlyTheEgoItself) {
  Perception p;
  add(p, kEgo);
  const Neighbours n = find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m);
  EXPECT_EQ(n.l1, nullptr);
  EXPECT_EQ(n.f1, nullptr);
}

TEST(FindNeighbours, AVehicleInALateralMoveCountsInBothLanes) {
  // "mover" at 60 leaves L2 for L1 (A4: it occupies both), nearer than l1 (80) and l2 (70):
  //
  //   position:          40   50   60   70   80
  //   L2 target         [f2]      [mover] [l2]
  //   L1 origin      [f1]   [ego] [mover]     [l1]
  Perception p = fig2_scene();
  add(p, moving("mover", 60.0, kTarget, kOrigin));
  const Neighbours n = find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m);
  EXPECT_STREQ(id_of(n.l1), "mover");
  EXPECT_STREQ(id_of(n.l2), "mover");
  EXPECT_STREQ(id_of(n.f1), "f1");
  EXPECT_STREQ(id_of(n.f2), "f2");
}

TEST(FindNeighbours, AVehicleMergingFromTheOtherSideCountsInTheOriginLane) {
  // "cutter" at 45 moves L0 -> L1 (Fig 11 type: a merge into the ego's lane from the far side); it is f1 now.
  //
  //   position:      35   45   50
  //   L1 origin   [f1] [cutter] [ego]
  //   L0               [cutter]
  Perception p = fig2_scene();
  add(p, moving("cutter", 45.0, kL0, kOrigin));
  const Neighbours n = find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m);
  EXPECT_STREQ(id_of(n.f1), "cutter");
  EXPECT_STREQ(id_of(n.f2), "f2");
}

TEST(FindNeighbours, TheEgoInALateralMoveDoesNotChangeWhoItsNeighboursAre) {
  // The lanes are the arguments, not the ego's own lane fields.
  const Perception p = fig2_scene();
  const VehicleState ego = moving("ego", 50.0, kOrigin, kTarget);
  const Neighbours n = find_neighbours(ego, kOrigin, kTarget, p, kParams.search_horizon_m);
  EXPECT_STREQ(id_of(n.l1), "l1");
  EXPECT_STREQ(id_of(n.f2), "f2");
}

TEST(FindNeighbours, SamePositionAsTheEgoIsBehind) {
  // "Ahead" is a front bumper strictly ahead of the ego's: side by side (dx = 0) is f2, one ulp ahead is l2.
  Perception p;
  add(p, vehicle("beside", 50.0, kTarget));
  Neighbours n = find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m);
  EXPECT_STREQ(id_of(n.f2), "beside");
  EXPECT_EQ(n.l2, nullptr);

  p.clear();
  add(p, vehicle("nose_ahead", std::nextafter(50.0, 100.0), kTarget));
  n = find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m);
  EXPECT_STREQ(id_of(n.l2), "nose_ahead");
  EXPECT_EQ(n.f2, nullptr);
}

TEST(FindNeighbours, HorizonIsInclusive) {
  // Ego at 50, horizon 200: at 250 (dx = +200) and -150 (dx = -200) still neighbours; one ulp further not.
  Perception p;
  add(p, vehicle("ahead_at_horizon", 250.0, kTarget));
  add(p, vehicle("behind_at_horizon", -150.0, kTarget));
  Neighbours n = find_neighbours(kEgo, kOrigin, kTarget, p, 200.0);
  EXPECT_STREQ(id_of(n.l2), "ahead_at_horizon");
  EXPECT_STREQ(id_of(n.f2), "behind_at_horizon");

  p.clear();
  add(p, vehicle("ahead_beyond", std::nextafter(250.0, 300.0), kTarget));
  add(p, vehicle("behind_beyond", std::nextafter(-150.0, -300.0), kTarget));
  n = find_neighbours(kEgo, kOrigin, kTarget, p, 200.0);
  EXPECT_EQ(n.l2, nullptr);
  EXPECT_EQ(n.f2, nullptr);
}

TEST(FindNeighbours, ASmallHorizonHidesTheFarOnes) {
  // Horizon 12 m around the ego at 50: only f2 (40, dx = -10) is within it.
  const Perception p = fig2_scene();
  const Neighbours n = find_neighbours(kEgo, kOrigin, kTarget, p, 12.0);
  EXPECT_STREQ(id_of(n.f2), "f2");
  EXPECT_EQ(n.l1, nullptr);
  EXPECT_EQ(n.f1, nullptr);
  EXPECT_EQ(n.l2, nullptr);
}

TEST(FindNeighbours, SameLaneAsTargetGivesNoTargetNeighbours) {
  const Perception p = fig2_scene();
  const Neighbours n = find_neighbours(kEgo, kOrigin, kOrigin, p, kParams.search_horizon_m);
  EXPECT_STREQ(id_of(n.l1), "l1");
  EXPECT_STREQ(id_of(n.f1), "f1");
  EXPECT_EQ(n.l2, nullptr);
  EXPECT_EQ(n.f2, nullptr);
}

TEST(FindNeighbours, TiesGoToTheFirstIdSoRunsAreReproducible) {
  // Two leaders at the same distance: the map is ordered by id, the first ("a") wins, whatever the insert order.
  Perception p;
  add(p, vehicle("b", 80.0, kOrigin));
  add(p, vehicle("a", 80.0, kOrigin));
  const Neighbours n = find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m);
  EXPECT_STREQ(id_of(n.l1), "a");
}

TEST(OccupiesLane, OwnLaneAndTargetDuringAMove) {
  EXPECT_TRUE(occupies_lane(vehicle("v", 0.0, 1), 1));
  EXPECT_FALSE(occupies_lane(vehicle("v", 0.0, 1), 2));
  const VehicleState m = moving("m", 0.0, 1, 2);
  EXPECT_TRUE(occupies_lane(m, 1));
  EXPECT_TRUE(occupies_lane(m, 2));
  EXPECT_FALSE(occupies_lane(m, 0));
  EXPECT_FALSE(occupies_lane(m, 3));
}

// --- Gaps and the scene -------------------------------------------------------------------------------------------

TEST(Gaps, BumperToBumper) {
  // d(ego, l1) = 80 - 5 - 50 = 25 (leader's rear at 75, ego's front at 50)
  EXPECT_NEAR(gap_ahead(kEgo, vehicle("l1", 80.0, kOrigin), kParams), 25.0, kTolerance);
  // d(ego, f2) = 50 - 5 - 40 = 5 (ego's rear at 45, f2's front at 40)
  EXPECT_NEAR(gap_behind(kEgo, vehicle("f2", 40.0, kTarget), kParams), 5.0, kTolerance);
  // Side by side: 50 - 5 - 50 = -5 (overlap)
  EXPECT_NEAR(gap_behind(kEgo, vehicle("f2", 50.0, kTarget), kParams), -5.0, kTolerance);
  // Touching: leader at 55 -> 55 - 5 - 50 = 0
  EXPECT_EQ(gap_ahead(kEgo, vehicle("l1", 55.0, kOrigin), kParams), 0.0);
}

TEST(Gaps, VehicleLengthFromParams) {
  Params p;
  p.vehicle_length_m = 4.0;
  // 80 - 4 - 50 = 26; 50 - 4 - 40 = 6
  EXPECT_NEAR(gap_ahead(kEgo, vehicle("l1", 80.0, kOrigin), p), 26.0, kTolerance);
  EXPECT_NEAR(gap_behind(kEgo, vehicle("f2", 40.0, kTarget), p), 6.0, kTolerance);
}

TEST(GapScene, FromTheNeighbours) {
  Perception p;
  add(p, vehicle("l1", 80.0, kOrigin, 18.0, -0.5));
  add(p, vehicle("f1", 35.0, kOrigin, 21.0, 0.0));
  add(p, vehicle("l2", 70.0, kTarget, 22.0, 0.3));
  add(p, vehicle("f2", 40.0, kTarget, 19.0, 1.0));
  VehicleState ego = kEgo;
  ego.speed_mps = 20.5;
  const Neighbours n = find_neighbours(ego, kOrigin, kTarget, p, kParams.search_horizon_m);
  const GapScene s = gap_scene(ego, n, kParams);
  EXPECT_EQ(s.v_ego_mps, 20.5);
  ASSERT_TRUE(s.l1.has_value());
  ASSERT_TRUE(s.l2.has_value());
  ASSERT_TRUE(s.f2.has_value());
  // l1: 80 - 5 - 50 = 25; l2: 70 - 5 - 50 = 15; f2: 50 - 5 - 40 = 5
  EXPECT_NEAR(s.l1->gap_m, 25.0, kTolerance);
  EXPECT_EQ(s.l1->speed_mps, 18.0);
  EXPECT_EQ(s.l1->accel_mps2, -0.5);
  EXPECT_NEAR(s.l2->gap_m, 15.0, kTolerance);
  EXPECT_EQ(s.l2->speed_mps, 22.0);
  EXPECT_EQ(s.l2->accel_mps2, 0.3);
  EXPECT_NEAR(s.f2->gap_m, 5.0, kTolerance);
  EXPECT_EQ(s.f2->speed_mps, 19.0);
  EXPECT_EQ(s.f2->accel_mps2, 1.0);
}

TEST(GapScene, AbsentNeighboursAreAbsent) {
  const GapScene s = gap_scene(kEgo, Neighbours{}, kParams);
  EXPECT_EQ(s.v_ego_mps, 20.0);
  EXPECT_FALSE(s.l1.has_value());
  EXPECT_FALSE(s.l2.has_value());
  EXPECT_FALSE(s.f2.has_value());
}

// --- stream_fresh ---------------------------------------------------------------------------------------------------

TEST(StreamFresh, AtTheFreshnessBoundaryExactly) {
  // stamp 1 s, state_freshness 500 ms: age 500 ms is fresh, 500 ms + 1 ns is stale.
  VehicleState v = vehicle("f2", 40.0, kTarget);
  v.stamp = std::chrono::seconds{1};
  const Perceived peer{v, false};
  EXPECT_TRUE(stream_fresh(peer, std::chrono::seconds{1}, kParams));
  EXPECT_TRUE(stream_fresh(peer, std::chrono::milliseconds{1499}, kParams));
  EXPECT_TRUE(stream_fresh(peer, std::chrono::milliseconds{1500}, kParams));
  EXPECT_FALSE(stream_fresh(peer, std::chrono::milliseconds{1500} + std::chrono::nanoseconds{1}, kParams));
  EXPECT_FALSE(stream_fresh(peer, std::chrono::seconds{10}, kParams));
}

TEST(StreamFresh, FollowsTheParam) {
  Params p;
  p.state_freshness = std::chrono::milliseconds{100};
  VehicleState v = vehicle("f2", 40.0, kTarget);
  v.stamp = Time{0};
  const Perceived peer{v, false};
  EXPECT_TRUE(stream_fresh(peer, std::chrono::milliseconds{100}, p));
  EXPECT_FALSE(stream_fresh(peer, std::chrono::milliseconds{100} + std::chrono::nanoseconds{1}, p));
}

TEST(StreamFresh, ALostStreamIsNeverFresh) {
  VehicleState v = vehicle("f2", 40.0, kTarget);
  v.stamp = std::chrono::seconds{1};
  const Perceived lost{v, true};
  EXPECT_FALSE(stream_fresh(lost, std::chrono::seconds{1}, kParams));
  EXPECT_FALSE(stream_fresh(lost, std::chrono::milliseconds{1200}, kParams));
}

}  // namespace
}  // namespace row
