// The clock master: tick 0 once every vehicle is ready, each next tick once every report of the step is in, with
// the sum of what was written.
#include <gtest/gtest.h>

#include "row/fleet/clock_master.hpp"

namespace row::fleet {
namespace {

using std::chrono::milliseconds;

TEST(ClockMaster, FirstTickWaitsForEveryVehicleToBeReady) {
  ClockMaster m({"a", "b"}, milliseconds{100}, 3);
  EXPECT_FALSE(m.due());
  EXPECT_EQ(m.missing(), (std::vector<VehicleId>{"a", "b"}));
  m.on_report({"a", 0, 0});
  EXPECT_FALSE(m.due());
  EXPECT_EQ(m.missing(), (std::vector<VehicleId>{"b"}));
  m.on_report({"b", 0, 0});
  const auto tick = m.due();
  ASSERT_TRUE(tick);
  EXPECT_EQ(tick->step, 0U);
  EXPECT_EQ(tick->time, Time{0});
  EXPECT_EQ(tick->expected_samples, 2U);  // the two initial states
  EXPECT_FALSE(m.due());                  // once
}

TEST(ClockMaster, NextTickSumsTheReportsAndRunsToTheLastStep) {
  ClockMaster m({"a", "b"}, milliseconds{100}, 2);
  m.on_report({"a", 0, 0});
  m.on_report({"b", 0, 0});
  ASSERT_TRUE(m.due());
  m.on_report({"a", 1, 3});
  EXPECT_FALSE(m.due());
  m.on_report({"a", 1, 3});  // a duplicate changes nothing
  m.on_report({"x", 1, 9});  // nor does a stranger
  m.on_report({"b", 1, 1});
  const auto tick = m.due();
  ASSERT_TRUE(tick);
  EXPECT_EQ(tick->step, 1U);
  EXPECT_EQ(tick->time, milliseconds{100});
  EXPECT_EQ(tick->expected_samples, 4U);
  EXPECT_EQ(m.written_in(0), 4U);
  EXPECT_FALSE(m.finished());
  m.on_report({"a", 2, 1});
  m.on_report({"b", 2, 1});
  EXPECT_FALSE(m.due());  // no tick 2: the run has two steps
  EXPECT_TRUE(m.finished());
  EXPECT_EQ(m.written_in(1), 2U);
  EXPECT_EQ(m.written_in(-1), 2U);
}

TEST(ClockMaster, NamesTheVehiclesItWaitsFor) {
  ClockMaster m({"c", "a", "b"}, milliseconds{100}, 5);
  for (const char* v : {"a", "b", "c"}) m.on_report({v, 0, 0});
  ASSERT_TRUE(m.due());
  m.on_report({"b", 1, 2});
  EXPECT_EQ(m.awaited(), 0);
  EXPECT_EQ(m.missing(), (std::vector<VehicleId>{"a", "c"}));
}

}  // namespace
}  // namespace row::fleet
