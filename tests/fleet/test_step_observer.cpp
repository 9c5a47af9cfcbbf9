// The fleet's observer of a lockstep run (row/fleet/step_observer.hpp): a step is released once all of it has come,
// and a vehicle the run dropped writes nothing into it any more.
//
// The bug this guards against ("t4 ran into t4" right after t4 was dropped as lost): a vehicle dropped for silence
// that was only slow goes on stepping (its ticks expect none of its samples, so it never waits for itself). Its
// samples are counted in no step's total, so they arrive at the observer whenever they do: one that comes after its
// step was released stays in the inbox and comes out with the next step, beside the same vehicle's newer state, and
// the referee saw two t4 one step apart. One that comes before the drop made a step look complete early.
#include <gtest/gtest.h>

#include "row/fleet/clock_master.hpp"
#include "row/fleet/step_observer.hpp"
#include "row/vehicle/referee.hpp"

namespace row::fleet {
namespace {

using std::chrono::milliseconds;
constexpr Duration kStep = milliseconds{100};

// x's state at the end of step k (stamp (k + 1) * step; step -1: the initial state), 2 m on per step.
VehicleState state(const char* id, Step k, double x0 = 0.0) {
  VehicleState s;
  s.id = id;
  s.lane = 2;
  s.target_lane = 2;
  s.speed_mps = 20.0;
  s.position_m = x0 + 2.0 * static_cast<double>(k + 1);
  s.stamp = step_time(k + 1, kStep);
  return s;
}

class StepObserverTest : public ::testing::Test {
 protected:
  // Every vehicle ready with its initial state; step -1 released, tick 0 sent.
  void start(const std::vector<VehicleId>& ids) {
    for (std::size_t i = 0; i < ids.size(); ++i) {
      observer_.add(state(ids[i].c_str(), -1, 50.0 * static_cast<double>(i)));
      master_.on_report({ids[i], 0, 0});
    }
    release();
    ASSERT_TRUE(master_.due());
  }
  // `who` wrote its state of step k (one sample) and reported it.
  void step_of(const char* who, Step k, double x0) {
    observer_.add(state(who, k, x0));
    master_.on_report({who, static_cast<std::uint64_t>(k + 1), 1});
  }
  void release() {
    observer_.release(master_, [&](Step k, const std::vector<Message>& m) { released_.emplace_back(k, m); });
  }
  std::size_t states_of(const VehicleId& id, std::size_t i) const {
    std::size_t n = 0;
    for (const auto& m : released_.at(i).second) {
      if (const auto* s = std::get_if<VehicleState>(&m)) n += s->id == id;
    }
    return n;
  }

  ClockMaster master_{{"a", "b", "t4"}, kStep, 10};
  StepObserver observer_{kStep};
  std::vector<std::pair<Step, std::vector<Message>>> released_;
};

TEST_F(StepObserverTest, WithoutTheDropALateSampleOfADroppedVehicleComesOutBesideItsNewerOne) {
  // What the fleet did before StepObserver::drop: the cause of "t4 ran into t4".
  start({"a", "b", "t4"});
  step_of("a", 0, 0.0);
  step_of("b", 0, 50.0);
  step_of("t4", 0, 100.0);
  release();
  ASSERT_TRUE(master_.due());
  step_of("a", 1, 0.0);
  step_of("b", 1, 50.0);  // t4 is slow: no report of step 1 within the loss bound
  master_.drop("t4");
  release();
  ASSERT_EQ(released_.back().first, 1);
  observer_.add(state("t4", 1, 100.0));  // it was only slow: its step 1 comes late, and it goes on
  ASSERT_TRUE(master_.due());
  step_of("a", 2, 0.0);
  step_of("b", 2, 50.0);
  observer_.add(state("t4", 2, 100.0));
  release();
  ASSERT_EQ(released_.back().first, 2);
  EXPECT_EQ(states_of("t4", released_.size() - 1), 2U);  // step 2 holds t4 twice, 2 m apart
  std::vector<VehicleState> states;
  for (const auto& m : released_.back().second) {
    if (const auto* s = std::get_if<VehicleState>(&m)) states.push_back(*s);
  }
  const auto pairs = find_collisions(states, {}, Params{});
  EXPECT_TRUE(pairs.empty()) << pairs.front().rear << " ran into " << pairs.front().front;  // no pair of one id
}

TEST_F(StepObserverTest, ADroppedVehiclesSamplesFromItsDropStepOnAreNoPartOfTheRun) {
  start({"a", "b", "t4"});
  step_of("a", 0, 0.0);
  step_of("b", 0, 50.0);
  step_of("t4", 0, 100.0);
  release();
  ASSERT_TRUE(master_.due());
  step_of("a", 1, 0.0);
  step_of("b", 1, 50.0);
  master_.drop("t4");
  observer_.drop("t4", 1);
  release();
  observer_.add(state("t4", 1, 100.0));  // late
  ASSERT_TRUE(master_.due());
  step_of("a", 2, 0.0);
  step_of("b", 2, 50.0);
  observer_.add(state("t4", 2, 100.0));  // still running
  release();
  ASSERT_EQ(released_.size(), 4U);    // steps -1, 0, 1, 2
  EXPECT_EQ(states_of("t4", 1), 1U);  // step 0: it was in the run
  EXPECT_EQ(states_of("t4", 2), 0U);
  EXPECT_EQ(states_of("t4", 3), 0U);
  EXPECT_EQ(states_of("a", 3), 1U);
  EXPECT_EQ(states_of("b", 3), 1U);
}

TEST_F(StepObserverTest, ASampleOfADroppedVehicleHeldAtTheDropNoLongerCompletesAStep) {
  start({"a", "b", "t4"});
  step_of("a", 0, 0.0);
  step_of("b", 0, 50.0);
  step_of("t4", 0, 100.0);
  release();
  ASSERT_TRUE(master_.due());
  step_of("a", 1, 0.0);
  observer_.add(state("t4", 1, 100.0));  // t4's state came, its report did not
  master_.on_report({"b", 2, 1});        // b's report came before its state
  master_.drop("t4");                    // the step's total: a's 1 + b's 1
  observer_.drop("t4", 1);
  release();
  EXPECT_EQ(released_.back().first, 0);  // t4's sample does not stand in for b's
  observer_.add(state("b", 1, 50.0));
  release();
  ASSERT_EQ(released_.back().first, 1);
  EXPECT_EQ(states_of("b", released_.size() - 1), 1U);
  EXPECT_EQ(states_of("t4", released_.size() - 1), 0U);
}

TEST_F(StepObserverTest, DropIsIdempotentAndKeepsTheEarlierStep) {
  start({"a", "b", "t4"});
  observer_.drop("t4", 0);
  observer_.drop("t4", 5);  // later: changes nothing
  step_of("a", 0, 0.0);
  step_of("b", 0, 50.0);
  observer_.add(state("t4", 0, 100.0));
  master_.drop("t4");
  release();
  ASSERT_EQ(released_.back().first, 0);
  EXPECT_EQ(states_of("t4", released_.size() - 1), 0U);
  EXPECT_EQ(states_of("t4", 0), 1U);  // its initial state, from before the drop, stays
}

}  // namespace
}  // namespace row::fleet
