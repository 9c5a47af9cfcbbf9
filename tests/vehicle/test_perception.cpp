/// @file
/// @brief Perception: who l1, f1, l2, f2 are (Fig 2), the gaps the rules judge, and when a peer's stream is fresh.
///
/// Positions are of the front bumper (messages.hpp); every vehicle is 5 m long.

#include "row/vehicle/perception.hpp"

#include "row/model/random.hpp"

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

// --- the lane index: find_neighbours (binary search) against find_neighbours_by_walk (the definition) ----------------

void expect_same(const Neighbours& a, const Neighbours& b, const std::string& where) {
  EXPECT_EQ(a.l1, b.l1) << where << ": l1 " << id_of(a.l1) << " vs " << id_of(b.l1);
  EXPECT_EQ(a.f1, b.f1) << where << ": f1 " << id_of(a.f1) << " vs " << id_of(b.f1);
  EXPECT_EQ(a.l2, b.l2) << where << ": l2 " << id_of(a.l2) << " vs " << id_of(b.l2);
  EXPECT_EQ(a.f2, b.f2) << where << ": f2 " << id_of(a.f2) << " vs " << id_of(b.f2);
}

TEST(FindNeighbours, TiesByRoundingGoToTheFirstIdToo) {
  // Two distinct positions can be equally far from the ego once dx is rounded: with the ego at -1, dx of 1 and of
  // the next double after 1 are both 2. The walk keeps the first by id; so must the index, which sees the further
  // one second. The same behind the ego, at +1 and -1 and the double before -1.
  const double near = 1.0;
  const double far = std::nextafter(1.0, 2.0);
  ASSERT_EQ(near - -1.0, far - -1.0) << "the scene needs two positions at one rounded distance";
  Perception p;
  add(p, vehicle("z_near", near, kOrigin));
  add(p, vehicle("a_far", far, kOrigin));  // further by position, as far by dx, first by id: it is l1
  add(p, vehicle("y_near", -near, kTarget));
  add(p, vehicle("b_far", -far, kTarget));  // the same behind: f2
  const VehicleState ahead_of = vehicle("ego", -1.0, kOrigin);
  const VehicleState behind_of = vehicle("ego", 1.0, kOrigin);
  Neighbours n = find_neighbours(ahead_of, kOrigin, kTarget, p, 100.0);
  EXPECT_STREQ(id_of(n.l1), "a_far");
  expect_same(n, find_neighbours_by_walk(ahead_of, kOrigin, kTarget, p, 100.0), "rounding tie ahead");
  n = find_neighbours(behind_of, kOrigin, kTarget, p, 100.0);
  EXPECT_STREQ(id_of(n.f2), "b_far");
  expect_same(n, find_neighbours_by_walk(behind_of, kOrigin, kTarget, p, 100.0), "rounding tie behind");
}

TEST(FindNeighbours, NonFinitePositionsFallBackToTheWalk) {
  Perception p = fig2_scene();
  add(p, vehicle("nan", std::numeric_limits<double>::quiet_NaN(), kOrigin));
  const Neighbours n = find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m);
  expect_same(n, find_neighbours_by_walk(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m), "NaN in the map");
  const VehicleState lost_ego = vehicle("ego", std::numeric_limits<double>::infinity(), kOrigin);
  expect_same(find_neighbours(lost_ego, kOrigin, kTarget, p, kParams.search_horizon_m),
              find_neighbours_by_walk(lost_ego, kOrigin, kTarget, p, kParams.search_horizon_m), "ego at infinity");
}

TEST(FindNeighbours, TheIndexFollowsEveryChangeToTheMap) {
  // The index is rebuilt after a change: move a vehicle past the ego, start and end a lateral move, add and erase.
  Perception p = fig2_scene();
  auto check = [&](const std::string& where) {
    expect_same(find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m),
                find_neighbours_by_walk(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m), where);
  };
  check("fig2");
  p["l1"].state.position_m = 45.0;  // l1 drops behind the ego: now f1
  check("l1 moved behind");
  EXPECT_STREQ(id_of(find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m).f1), "l1");
  p["side"].state.target_lane = kOrigin;  // side starts moving into the origin lane at 55: the new l1
  check("side moving");
  EXPECT_STREQ(id_of(find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m).l1), "side");
  p["side"].state.target_lane = kL0;
  check("side back");
  add(p, vehicle("aa_new", 51.0, kTarget));
  check("inserted");
  EXPECT_STREQ(id_of(find_neighbours(kEgo, kOrigin, kTarget, p, kParams.search_horizon_m).l2), "aa_new");
  p.erase("aa_new");
  check("erased");
  for (auto& [id, v] : p) v.state.position_m += 1000.0;  // a write through the non-const iterator
  check("all moved");
  p.clear();
  check("cleared");
}

TEST(FindNeighbours, AgreesWithTheWalkOnRandomScenes) {
  // Seeded scenes on three lanes with ties in position, vehicles in lateral moves, the ego's own entry (at its
  // position or, as a fleet may hold it, elsewhere), horizons small and large; each scene then moves, as a step does.
  Rng rng(20261212);
  for (int scene = 0; scene < 400; ++scene) {
    Perception p;
    const int count = 1 + static_cast<int>(rng.uniform() * 40.0);
    for (int i = 0; i < count; ++i) {
      const LaneIndex lane = static_cast<LaneIndex>(rng.uniform() * 3.0);
      // Positions on a 2.5 m grid, so that equal positions (ties) are common.
      const double x = std::floor(rng.uniform() * 200.0) * 2.5 - 250.0;
      VehicleState v = vehicle("v" + std::to_string(static_cast<int>(rng.uniform() * 60.0)), x, lane);
      if (rng.uniform() < 0.2) v.target_lane = lane == 0 ? 1 : lane - 1;
      add(p, v);
    }
    VehicleState ego = vehicle("ego", std::floor(rng.uniform() * 200.0) * 2.5 - 250.0, kOrigin);
    const double self = rng.uniform();
    if (self < 0.4) add(p, ego);
    if (self >= 0.4 && self < 0.6) add(p, vehicle("ego", ego.position_m + 7.5, kOrigin));
    for (int step = 0; step < 5; ++step) {
      for (const double horizon : {0.0, 2.5, 30.0, 200.0, 1e9}) {
        for (const LaneIndex target : {kL0, kOrigin, kTarget}) {
          expect_same(find_neighbours(ego, kOrigin, target, p, horizon),
                      find_neighbours_by_walk(ego, kOrigin, target, p, horizon),
                      "scene " + std::to_string(scene) + " step " + std::to_string(step) + " horizon " +
                          std::to_string(horizon) + " target " + std::to_string(target));
        }
      }
      for (auto& [id, v] : p) v.state.position_m += std::floor(rng.uniform() * 4.0) * 2.5;
      ego.position_m += 5.0;
      if (::testing::Test::HasFailure()) return;
    }
  }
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
