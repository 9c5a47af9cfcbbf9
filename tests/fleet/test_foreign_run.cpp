// ForeignRunWatch: the signs that another run shares the domain, and none in a run of its own.
#include <gtest/gtest.h>

#include "row/fleet/foreign_run.hpp"

namespace row::fleet {
namespace {

ForeignRunWatch watch() { return ForeignRunWatch({"ego", "f2"}); }

TEST(ForeignRunWatch, ARunOfItsOwnShowsNoSign) {
  auto w = watch();
  w.on_report({"ego", 0, 0});
  w.on_report({"f2", 0, 0});
  w.started();
  for (std::uint64_t k = 1; k <= 3; ++k) {
    w.on_report({"f2", k, 2});
    w.on_report({"ego", k, 1});
  }
  EXPECT_EQ(w.sign(), std::nullopt);
}

TEST(ForeignRunWatch, AnyTickIsAnotherMasters) {
  auto w = watch();
  w.on_tick({7, {}, 0});
  ASSERT_TRUE(w.sign());
  EXPECT_NE(w.sign()->find("another clock master"), std::string::npos) << *w.sign();
}

TEST(ForeignRunWatch, AVehicleNotInTheScenario) {
  auto w = watch();
  w.on_report({"t9", 0, 0});
  ASSERT_TRUE(w.sign());
  EXPECT_NE(w.sign()->find("'t9'"), std::string::npos) << *w.sign();
}

TEST(ForeignRunWatch, TwoReadyReportsOfOneVehicle) {
  auto w = watch();
  w.on_report({"ego", 0, 0});
  EXPECT_EQ(w.sign(), std::nullopt);
  w.on_report({"ego", 0, 0});
  ASSERT_TRUE(w.sign());
  EXPECT_NE(w.sign()->find("second report of step 0 from ego"), std::string::npos) << *w.sign();
}

TEST(ForeignRunWatch, AStepBeforeTheStart) {
  auto w = watch();
  w.on_report({"ego", 12, 1});
  ASSERT_TRUE(w.sign());
  EXPECT_NE(w.sign()->find("before this run started"), std::string::npos) << *w.sign();
}

TEST(ForeignRunWatch, AReadyReportAfterTheStart) {
  auto w = watch();
  w.started();
  w.on_report({"f2", 0, 0});
  ASSERT_TRUE(w.sign());
  EXPECT_NE(w.sign()->find("after this run started"), std::string::npos) << *w.sign();
}

TEST(ForeignRunWatch, ALateInitialState) {
  auto w = watch();
  w.on_late_initial_state("ego");
  ASSERT_TRUE(w.sign());
  EXPECT_NE(w.sign()->find("initial state of ego"), std::string::npos) << *w.sign();
}

TEST(ForeignRunWatch, TheFirstSignStands) {
  auto w = watch();
  w.on_report({"t9", 0, 0});
  w.on_tick({1, {}, 0});
  EXPECT_NE(w.sign()->find("'t9'"), std::string::npos) << *w.sign();
}

}  // namespace
}  // namespace row::fleet
