// The lockstep supervisor on a manual clock: ticks once every vehicle reported, a silent vehicle lost at the loss
// bound (not a step before), a stall at the start-up and step bounds, a crashed vehicle lost and the run going on
// without it, a vehicle that exits before tick 0 failing the run.
#include "row/fleet/lockstep_supervisor.hpp"

#include "row/fleet/vehicle_runner.hpp"

#include <gtest/gtest.h>

namespace row::fleet {
namespace {

using std::chrono::milliseconds;

constexpr Duration kStep = milliseconds{100};

SupervisorBounds bounds() {
  SupervisorBounds b;
  b.startup = milliseconds{20000};
  b.step = milliseconds{10000};
  b.loss = milliseconds{5000};
  return b;
}

VehicleState initial(const VehicleId& id) {
  VehicleState s;
  s.id = id;
  s.lane = 1;
  return s;
}

/// Three vehicles a, b, c: all ready at t = 0, tick 0 published.
struct ThreeVehicles {
  LockstepSupervisor run{{"a", "b", "c"}, kStep, 10, bounds(), Duration{0}};
  ThreeVehicles() {
    for (const char* id : {"a", "b", "c"}) {
      run.on_sample(initial(id));
      run.on_report(StepReport{id, ready_report, 0});
    }
    run.release([](Step, const std::vector<Message>&) {});
    const auto ticks = run.due_ticks(Duration{0});
    EXPECT_EQ(ticks.size(), 1u);
    EXPECT_EQ(run.awaited(), 0);
  }
  /// `id` finished step k, having written one state (stamped at the step's end).
  void step(const VehicleId& id, Step k) {
    VehicleState s = initial(id);
    s.stamp = step_time(k + 1, kStep);
    s.seq = static_cast<std::uint64_t>(k + 1);
    run.on_sample(s);
    run.on_report(StepReport{id, static_cast<std::uint64_t>(k + 1), 1});
  }
};

TEST(LockstepSupervisor, TickZeroOnlyWhenEveryVehicleIsReady) {
  LockstepSupervisor run({"a", "b"}, kStep, 10, bounds(), Duration{0});
  run.on_sample(initial("a"));
  run.on_sample(initial("b"));
  run.on_report(StepReport{"a", ready_report, 0});
  run.release([](Step, const std::vector<Message>&) {});
  EXPECT_TRUE(run.due_ticks(milliseconds{10}).empty());
  run.on_report(StepReport{"b", ready_report, 0});
  run.release([](Step, const std::vector<Message>&) {});
  const auto ticks = run.due_ticks(milliseconds{30});
  ASSERT_EQ(ticks.size(), 1u);
  EXPECT_EQ(ticks[0].step, 0u);
  EXPECT_EQ(ticks[0].expected_samples, 2u);              // one initial state each
  EXPECT_TRUE(run.due_ticks(milliseconds{40}).empty());  // each tick once
}

TEST(LockstepSupervisor, ASilentVehicleIsLostAtTheLossBoundNotBefore) {
  ThreeVehicles r;
  r.step("a", 0);
  r.step("b", 0);                                                   // c stays silent from here
  EXPECT_TRUE(r.run.on_deadline(milliseconds{5000}).lost.empty());  // exactly the bound: not yet
  const auto verdict = r.run.on_deadline(milliseconds{5001});
  ASSERT_EQ(verdict.lost.size(), 1u);
  EXPECT_EQ(verdict.lost[0].id, "c");
  EXPECT_EQ(verdict.lost[0].step, 0);
  EXPECT_EQ(verdict.lost[0].why, "no report within 5000 ms");
  EXPECT_FALSE(verdict.stalled);
  // The run goes on without c: tick 1 expects what a and b wrote.
  r.run.release([](Step, const std::vector<Message>&) {});
  const auto ticks = r.run.due_ticks(milliseconds{5002});
  ASSERT_EQ(ticks.size(), 1u);
  EXPECT_EQ(ticks[0].step, 1u);
  EXPECT_EQ(ticks[0].expected_samples, 2u);
  EXPECT_EQ(r.run.master().vehicles().count("c"), 0u);
}

TEST(LockstepSupervisor, NobodyReportingIsAStallAtTheStepBoundAndNobodyIsLost) {
  ThreeVehicles r;
  EXPECT_FALSE(r.run.on_deadline(milliseconds{10000}).stalled);
  const auto verdict = r.run.on_deadline(milliseconds{10001});
  EXPECT_TRUE(verdict.lost.empty());
  ASSERT_TRUE(verdict.stalled);
  EXPECT_EQ(*verdict.stalled, "step 0: no report within 10000 ms from a, b, c");
}

TEST(LockstepSupervisor, AJoinThatDoesNotCompleteStallsAtTheStartUpBound) {
  LockstepSupervisor run({"a", "b"}, kStep, 10, bounds(), milliseconds{1000});
  run.on_report(StepReport{"a", ready_report, 0});
  EXPECT_TRUE(run.on_deadline(milliseconds{21000}).lost.empty());  // nobody is lost while joining
  EXPECT_FALSE(run.on_deadline(milliseconds{21000}).stalled);
  const auto verdict = run.on_deadline(milliseconds{21001});
  ASSERT_TRUE(verdict.stalled);
  EXPECT_EQ(*verdict.stalled, "start-up: not ready within 20000 ms from b");
  EXPECT_EQ(run.next_deadline(), milliseconds{21000});
}

TEST(LockstepSupervisor, ACrashedVehicleIsLostAndTheRunGoesOnWithoutIt) {
  ThreeVehicles r;
  r.step("a", 0);
  r.step("c", 0);
  const auto l = r.run.on_exit("b", "killed by signal 9");
  ASSERT_TRUE(l);
  EXPECT_EQ(l->id, "b");
  EXPECT_EQ(l->step, 0);  // it had not finished step 0
  EXPECT_EQ(l->why, "exited: killed by signal 9");
  r.run.release([](Step, const std::vector<Message>&) {});
  const auto ticks = r.run.due_ticks(milliseconds{60});
  ASSERT_EQ(ticks.size(), 1u);
  EXPECT_EQ(ticks[0].expected_samples, 2u);
  ASSERT_EQ(r.run.lost().size(), 1u);
}

TEST(LockstepSupervisor, AVehicleThatExitsAfterReportingLeavesFromTheNextStep) {
  ThreeVehicles r;
  r.step("a", 0);
  r.step("b", 0);
  const auto l = r.run.on_exit("b", "exited with code 3");
  ASSERT_TRUE(l);
  EXPECT_EQ(l->step, 1);  // its step 0 counts
  r.step("c", 0);
  r.run.release([](Step, const std::vector<Message>&) {});
  const auto ticks = r.run.due_ticks(milliseconds{80});
  ASSERT_EQ(ticks.size(), 1u);
  EXPECT_EQ(ticks[0].expected_samples, 3u);  // what all three wrote in step 0
}

TEST(LockstepSupervisor, AnExitBeforeTickZeroOrOfTheLastVehicleFailsTheRun) {
  LockstepSupervisor joining({"a", "b"}, kStep, 10, bounds(), Duration{0});
  EXPECT_FALSE(joining.on_exit("a", "exited with code 2"));
  LockstepSupervisor alone({"a"}, kStep, 10, bounds(), Duration{0});
  alone.on_sample(initial("a"));
  alone.on_report(StepReport{"a", ready_report, 0});
  alone.release([](Step, const std::vector<Message>&) {});
  ASSERT_EQ(alone.due_ticks(Duration{0}).size(), 1u);
  EXPECT_FALSE(alone.on_exit("a", "killed by signal 9"));
  EXPECT_FALSE(alone.on_exit("zz", "not in the run"));
}

TEST(LockstepSupervisor, TheLossBoundRestartsAfterALoss) {
  ThreeVehicles r;
  r.step("a", 0);
  ASSERT_EQ(r.run.on_deadline(milliseconds{5001}).lost.size(), 2u);  // b and c at once
  EXPECT_EQ(r.run.next_deadline(), milliseconds{5001} + milliseconds{5000});
}

}  // namespace
}  // namespace row::fleet
