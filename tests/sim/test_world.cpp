// The in-process world: lockstep delivery (a message sent at step k is heard at step k+1, never by its sender),
// collision detection with the A4 occupancy rule.
#include <gtest/gtest.h>

#include "row/sim/world.hpp"

namespace row::sim {
namespace {

using std::chrono::milliseconds;

VehicleState at(const char* id, LaneIndex lane, double x, LaneIndex target = -1, double progress = 0.0) {
  VehicleState v;
  v.id = id;
  v.lane = lane;
  v.target_lane = target < 0 ? lane : target;
  v.position_m = x;
  v.lateral_progress = progress;
  return v;
}

TEST(FindCollisions, SameLaneOverlapIsACollisionWithRearAndFront) {
  const Params p;
  // L2:  [b]=[a]   4.9 m apart front to front: overlap
  const auto c = find_collisions({at("a", 2, 10.0), at("b", 2, 5.1)}, milliseconds{500}, p);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].rear, "b");
  EXPECT_EQ(c[0].front, "a");
  EXPECT_EQ(c[0].at, milliseconds{500});
}

TEST(FindCollisions, ExactlyOneLengthApartTouchesButDoesNotOverlap) {
  EXPECT_TRUE(find_collisions({at("a", 2, 10.0), at("b", 2, 5.0)}, {}, Params{}).empty());
}

TEST(FindCollisions, DifferentLanesDoNotCollide) {
  EXPECT_TRUE(find_collisions({at("a", 1, 10.0), at("b", 2, 10.0)}, {}, Params{}).empty());
}

TEST(FindCollisions, ALateralMoveOccupiesBothLanes) {
  // L2: [f2]
  // L1:  [ego -> L2]   (A4: during the move the ego is in both lanes)
  EXPECT_EQ(find_collisions({at("ego", 1, 10.0, 2, 0.1), at("f2", 2, 7.0)}, {}, Params{}).size(), 1U);
  EXPECT_EQ(find_collisions({at("ego", 1, 10.0, 2, 0.1), at("l1", 1, 13.0)}, {}, Params{}).size(), 1U);
  EXPECT_TRUE(find_collisions({at("ego", 1, 10.0, 2, 0.1), at("x", 3, 10.0)}, {}, Params{}).empty());
}

TEST(World, MessagesArriveOneStepLaterAndNotAtTheSender) {
  Params p;
  World world(p, milliseconds{100});
  VehicleSetup ego;
  ego.id = "ego";
  ego.lane = 1;
  ego.target_lane = 2;
  ego.role = Role::merging;
  world.add(ego, Rng(1));
  VehicleSetup f2;
  f2.id = "f2";
  f2.lane = 2;
  f2.position_m = -55.0;  // gap 50 m: Eq 3 holds, the ego asks
  world.add(f2, Rng(2));
  VehicleSetup l2;
  l2.id = "l2";
  l2.lane = 2;
  l2.position_m = 55.0;
  world.add(l2, Rng(3));

  std::vector<std::pair<Time, Message>> log;
  world.on_message = [&](const Message& m, Time t) {
    if (!std::holds_alternative<VehicleState>(m)) log.emplace_back(t, m);
  };
  world.step();  // t = 0: the ego signals
  world.step();  // t = 0.1: the ego asks
  world.step();  // t = 0.2: f2 (rational) hears the request and consents
  world.step();  // t = 0.3: the ego hears the consent and starts
  std::vector<std::pair<Time, Topic>> seen;
  for (const auto& [t, m] : log) seen.emplace_back(t, topic_of(m));
  const std::vector<std::pair<Time, Topic>> expected{{Time{0}, Topic::merge_intent},
                                                     {milliseconds{100}, Topic::merge_request},
                                                     {milliseconds{200}, Topic::merge_response},
                                                     {milliseconds{300}, Topic::merge_status}};
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(world.now(), milliseconds{400});
  EXPECT_EQ(world.find("ego")->state().target_lane, 2);
}

}  // namespace
}  // namespace row::sim
