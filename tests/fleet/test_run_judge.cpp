// The run's judge (row/fleet/run_judge.hpp) as a fleet feeds it: a vehicle the run lost is told to it before the
// step it was lost in, and from then on every lateral move is judged against its area, with its last state taken on
// at its last speed (Referee::vehicle_lost). No processes.
//
//   L2   [t4 ->, lost]   <-- d -->   [ego's place]               traffic ->
//   L1                               [ego ->]
#include <gtest/gtest.h>

#include "row/core/areas.hpp"
#include "row/fleet/run_judge.hpp"

namespace row::fleet {
namespace {

using std::chrono::milliseconds;

scenario::Plan plan_of(std::vector<VehicleId> innocent = {}) {
  scenario::Plan plan;
  plan.vendor = "inproc";
  plan.step = milliseconds{100};
  plan.expect.innocent = std::move(innocent);
  return plan;
}

// A state at the end of step k: both vehicles at 20 m/s, 2 m a step.
VehicleState state(const char* id, LaneIndex lane, double x, Step k, LaneIndex target = -1) {
  VehicleState s;
  s.id = id;
  s.lane = lane;
  s.target_lane = target < 0 ? lane : target;
  s.position_m = x + 2.0 * static_cast<double>(k + 1);
  s.speed_mps = 20.0;
  s.stamp = step_time(k + 1, milliseconds{100});
  return s;
}

constexpr double kLength = 5.0;

// t4 drives `d` metres behind the ego's rear in the target lane; it is lost at step 3; the ego moves over at step
// `move_at` (a step of 3 or later), or never (-1).
void run(RunJudge& judge, double d, Step move_at) {
  const double t4_x = -kLength - d;
  for (Step k = -1; k < 3; ++k) judge.add_step(k, {state("ego", 1, 0.0, k), state("t4", 2, t4_x, k)});
  judge.add_lost({"t4", 3, "no report within 5000 ms"});
  for (Step k = 3; k < 10; ++k) {
    const bool moving = move_at >= 0 && k >= move_at;
    judge.add_step(k, {state("ego", 1, 0.0, k, moving ? 2 : -1)});
  }
}

TEST(RunJudge, AMergeIntoTheAreaOfAVehicleLostBeforeItIsFlagged) {
  const auto plan = plan_of({"ego"});
  RunJudge judge(plan);
  run(judge, 50.0, 6);  // F(f2,ego) = 29.5 m < 50 m < F+N = 108.7 m: only t4 could have granted it
  EXPECT_EQ(judge.lost_area_entries(), 1U);
  ASSERT_EQ(judge.referee().violations().size(), 1U);
  const Violation& v = judge.referee().violations()[0];
  EXPECT_EQ(v.vehicle, "ego");
  EXPECT_EQ(v.against, "t4");
  EXPECT_EQ(v.at, step_time(7, plan.step));  // judged with the states of step 6
  ASSERT_EQ(judge.unmet().size(), 1U);
  EXPECT_NE(judge.unmet()[0].find("entered_lost_area of t4"), std::string::npos) << judge.unmet()[0];
}

TEST(RunJudge, NoMergeOrAMergeClearOfTheLostVehiclesAreaIsQuiet) {
  const auto plan = plan_of({"ego"});
  RunJudge stays(plan);
  run(stays, 10.0, -1);  // close behind, but the ego keeps its lane
  EXPECT_EQ(stays.lost_area_entries(), 0U);
  EXPECT_TRUE(stays.unmet().empty());
  RunJudge clear(plan);
  run(clear, 120.0, 6);  // beyond F+N
  EXPECT_EQ(clear.lost_area_entries(), 0U);
  EXPECT_TRUE(clear.referee().violations().empty());
  EXPECT_TRUE(clear.referee().collisions().empty());
}

TEST(RunJudge, ALateStateOfALostVehicleIsNoPartOfTheRun) {
  // After t4 was lost, a state of it turns up beside an older one, right on the ego: neither a collision nor t4
  // against itself; the judge goes on with t4's last state from before the loss.
  const auto plan = plan_of();
  RunJudge judge(plan);
  for (Step k = -1; k < 3; ++k) judge.add_step(k, {state("ego", 1, 0.0, k), state("t4", 2, -60.0, k)});
  judge.add_lost({"t4", 3, "no report within 5000 ms"});
  judge.add_step(3, {state("ego", 1, 0.0, 3), state("t4", 1, -60.0, 2), state("t4", 1, 0.0, 3)});
  EXPECT_TRUE(judge.referee().collisions().empty());
  EXPECT_TRUE(judge.referee().collisions_now().empty());
  EXPECT_EQ(judge.referee().lost_states().at("t4").stamp, step_time(3, plan.step));
  EXPECT_EQ(judge.lost().size(), 1U);
}

TEST(RunJudge, ALossToldStepsAheadKeepsTheStatesBeforeIt) {
  // run_fleet tells of a loss at once, while the steps before it may still be on their way (the observer releases a
  // step once all of it has come): those steps' states of the lost vehicle are the run's, and the last of them is
  // the state its area is judged from.
  const auto plan = plan_of();
  RunJudge judge(plan);
  judge.add_step(-1, {state("ego", 1, 0.0, -1), state("t4", 2, -60.0, -1)});
  judge.add_lost({"t4", 3, "no report within 5000 ms"});
  for (Step k = 0; k < 3; ++k) judge.add_step(k, {state("ego", 1, 0.0, k), state("t4", 2, -60.0, k)});
  EXPECT_TRUE(judge.referee().lost_states().empty());  // not lost before step 3
  judge.add_step(3, {state("ego", 1, 0.0, 3)});
  ASSERT_EQ(judge.referee().lost_states().count("t4"), 1U);
  EXPECT_EQ(judge.referee().lost_states().at("t4").stamp, step_time(3, plan.step));  // its state of step 2
}

TEST(RunJudge, TwoStatesOfOneLiveVehicleInAStepAreJudgedOnce) {
  const auto plan = plan_of();
  RunJudge judge(plan);
  judge.add_step(-1, {state("ego", 1, 0.0, -1), state("t4", 2, -60.0, -1)});
  judge.add_step(0, {state("ego", 1, 0.0, 0), state("t4", 2, -60.0, -1), state("t4", 2, -60.0, 0)});
  EXPECT_TRUE(judge.referee().collisions().empty());
}

TEST(RunJudge, ASecondReportOfOneLossKeepsTheFirstStepAndTheNewerReason) {
  const auto plan = plan_of();
  RunJudge judge(plan);
  judge.add_step(-1, {state("ego", 1, 0.0, -1), state("t4", 2, -60.0, -1)});
  judge.add_lost({"t4", 0, "no state in step 0"});
  judge.add_lost({"t4", 4, "crashed"});
  ASSERT_EQ(judge.lost().size(), 1U);
  EXPECT_EQ(judge.lost()[0].step, 0);
  EXPECT_EQ(judge.lost()[0].why, "crashed");
}

}  // namespace
}  // namespace row::fleet
