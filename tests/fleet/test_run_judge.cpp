// The run's judge (row/fleet/run_judge.hpp) as a fleet feeds it: a vehicle the run lost is told to it before the
// step it was lost in, and from then on every lateral move is judged against its area, with its last state taken on
// at its last speed (Referee::vehicle_lost). No processes.
//
//   L2   [t4 ->, lost]   <-- d -->   [ego's place]               traffic ->
//   L1                               [ego ->]
#include <gtest/gtest.h>

#include "row/fleet/run_judge.hpp"
#include "row/model/areas.hpp"

namespace row::fleet {
namespace {

using std::chrono::milliseconds;

scenario::Plan plan_of(std::vector<VehicleId> innocent = {}) {
  scenario::Plan plan;
  plan.vendor = "inproc";
  plan.step = milliseconds{100};
  plan.expect.innocent = std::move(innocent);
  for (const char* id : {"ego", "t4"}) {  // the judge judges the scenario's vehicles only
    scenario::PlannedVehicle v;
    v.setup.id = id;
    plan.vehicles.push_back(v);
  }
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

// Claims against motion (issue 19): the judge goes by the states, a status that contradicts them is listed and not
// taken, an answer counts only from the addressee, and a vehicle the scenario does not have is named, not judged.
scenario::Plan merging_plan() {
  scenario::Plan plan = plan_of();
  plan.vehicles[0].setup.role = Role::merging;
  plan.vehicles[0].setup.lane = 1;
  plan.vehicles[0].setup.target_lane = 2;
  plan.expect.completes = {"ego"};
  return plan;
}

MergeStatus completed_status(const char* id, Step k) {
  MergeStatus s;
  s.vehicle = id;
  s.phase = MergePhase::completed;
  s.reason = StatusReason::lane_reached;
  s.stamp = step_time(k, milliseconds{100});
  return s;
}

TEST(RunJudge, ACompletedStatusTheStatesContradictIsListedAndNotTaken) {
  const auto plan = merging_plan();
  RunJudge judge(plan);
  judge.add_step(-1, {state("ego", 1, 0.0, -1), state("t4", 2, -60.0, -1)});
  judge.add_step(0, {state("ego", 1, 0.0, 0), state("t4", 2, -60.0, 0), completed_status("ego", 0)});
  EXPECT_FALSE(judge.completed_at("ego"));
  EXPECT_TRUE(judge.statuses().empty());
  ASSERT_EQ(judge.contradicted().size(), 1U);
  EXPECT_EQ(judge.contradicted()[0].status.vehicle, "ego");
  EXPECT_NE(judge.contradicted()[0].why.find("lane 1"), std::string::npos) << judge.contradicted()[0].why;
  EXPECT_FALSE(judge.tally().tallies().count("ego") > 0 && judge.tally().tallies().at("ego").last_status);
  ASSERT_EQ(judge.unmet().size(), 1U);
  EXPECT_EQ(judge.unmet()[0], "ego was to complete its lane change and did not");
}

TEST(RunJudge, TheStatesSayWhenALaneChangeCompleted) {
  const auto plan = merging_plan();
  RunJudge judge(plan);
  judge.add_step(-1, {state("ego", 1, 0.0, -1), state("t4", 2, -60.0, -1)});
  judge.add_step(0, {state("ego", 1, 0.0, 0, 2), state("t4", 2, -60.0, 0)});
  judge.add_step(1, {state("ego", 2, 0.0, 1), state("t4", 2, -60.0, 1)});  // in lane 2 at 0.2 s
  judge.add_step(2, {state("ego", 2, 0.0, 2), state("t4", 2, -60.0, 2), completed_status("ego", 2)});
  ASSERT_TRUE(judge.completed_at("ego"));
  EXPECT_EQ(*judge.completed_at("ego"), step_time(2, plan.step));  // the honest status's stamp
  EXPECT_TRUE(judge.contradicted().empty());
  EXPECT_EQ(judge.statuses().size(), 1U);
  EXPECT_TRUE(judge.unmet().empty());
}

TEST(RunJudge, AVehicleTheScenarioDoesNotHaveIsNamedOnceAndNotJudged) {
  const auto plan = plan_of();
  RunJudge judge(plan);
  judge.add_step(-1, {state("ego", 1, 0.0, -1), state("t4", 2, -60.0, -1), state("ghost2", 1, 3.0, -1)});
  judge.add_step(0, {state("ego", 1, 0.0, 0), state("t4", 2, -60.0, 0), state("ghost2", 1, 1.0, 0),
                     completed_status("ghost2", 0)});
  EXPECT_TRUE(judge.referee().collisions().empty());  // the ego's front bumper is inside ghost2
  EXPECT_EQ(judge.foreign(), std::vector<VehicleId>{"ghost2"});
  ASSERT_EQ(judge.contradicted().size(), 1U);
  EXPECT_EQ(judge.contradicted()[0].why, "no vehicle of the scenario");
}

TEST(RunJudge, AStateItsVehicleCouldNotHaveReachedIsListedAndNotJudged) {
  // A second stream under t4's id puts it 300 m ahead, right where the ego is about to be: not t4's motion.
  const auto plan = plan_of();
  RunJudge judge(plan);
  judge.add_step(-1, {state("ego", 1, 0.0, -1), state("t4", 2, -60.0, -1)});
  VehicleState spoof = state("t4", 1, 240.0, 0);  // 300 m ahead of where t4 is
  judge.add_step(0, {state("ego", 1, 0.0, 0), state("t4", 2, -60.0, 0), spoof});
  judge.add_step(1, {state("ego", 1, 0.0, 1), state("t4", 2, -60.0, 1), state("t4", 1, 2.0, 1)});
  ASSERT_EQ(judge.contradicted_states().size(), 2U);
  EXPECT_EQ(judge.contradicted_states()[0].state.position_m, spoof.position_m);
  EXPECT_NEAR(judge.contradicted_states()[0].expected_m, -58.0, 1e-9);
  EXPECT_TRUE(judge.referee().collisions().empty());  // the second one sat on the ego
  EXPECT_TRUE(follows_motion(state("t4", 2, -60.0, 0), state("t4", 2, -60.0, 1), plan.params));
  VehicleState braking = state("t4", 2, -60.0, 1);
  braking.position_m -= 0.5 * 6.0 * 0.01;  // the hardest braking over the step
  EXPECT_TRUE(follows_motion(state("t4", 2, -60.0, 0), braking, plan.params));
}

TEST(RunJudge, AVehicleThatStartsLateStepsOnFromItsInitialState) {
  // Real time: t4 started 2.2 s late; its initial state (stamp 0) is followed by a state at 2.3 s one step on.
  const auto plan = plan_of();
  RunJudge judge(plan);
  judge.add_step(-1, {state("ego", 1, 0.0, -1), state("t4", 2, -60.0, -1)});
  VehicleState first = state("t4", 2, -60.0, 0);  // x = -58 m: one step on
  first.stamp = step_time(23, plan.step);         // the end of step 22
  judge.add_step(22, {first});
  EXPECT_TRUE(judge.contradicted_states().empty());
  VehicleState far = state("t4", 2, -60.0, 22);  // a state where 2.3 s of motion would put it, after the one above
  far.stamp = step_time(24, plan.step);
  judge.add_step(23, {far});
  EXPECT_EQ(judge.contradicted_states().size(), 1U);
}

TEST(RunJudge, OnlyTheAddresseesAnswerCounts) {
  auto plan = merging_plan();
  scenario::PlannedVehicle l1;
  l1.setup.id = "l1";
  plan.vehicles.push_back(l1);
  RunJudge judge(plan);
  MergeRequest r;
  r.request_id = 7;
  r.from = "ego";
  r.to = "t4";
  r.sent_at = step_time(0, plan.step);
  MergeResponse forged;
  forged.request_id = 7;
  forged.from = "l1";
  forged.to = "ego";
  forged.decision = Decision::consent;
  forged.sent_at = step_time(1, plan.step);
  MergeResponse unknown = forged;
  unknown.from = "t4";
  unknown.request_id = 8;
  MergeResponse reject = forged;
  reject.from = "t4";
  reject.decision = Decision::reject;
  judge.add_step(0, {r});
  judge.add_step(1, {forged, unknown, reject});
  const MergeTally& t = judge.tally().tallies().at("ego");
  EXPECT_EQ(t.consents, 0U);
  EXPECT_EQ(t.rejects, 1U);
  ASSERT_EQ(judge.tally().uncounted().size(), 2U);
  EXPECT_EQ(judge.tally().uncounted()[0].answer.from, "l1");
  EXPECT_EQ(judge.tally().uncounted()[0].addressee, VehicleId{"t4"});
  EXPECT_FALSE(judge.tally().uncounted()[1].addressee);
}

}  // namespace
}  // namespace row::fleet
