// The calibration of the search speed: the bisection against functions whose crossing is known (exact brackets, a
// noisy function, the narrowing from values already known, refusals), and a small real fit whose every value runs
// the same trials and whose interval holds the fit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "row/experiment/calibration.hpp"

namespace row::experiment {
namespace {

TEST(Bisection, FindsTheCrossingOfALine) {
  int calls = 0;
  const auto f = [&](double x) {
    ++calls;
    return 200.0 - 10.0 * x;  // 120 at x = 8
  };
  const auto c = bisect_decreasing(f, 0.0, 16.0, 120.0, 0.01);
  ASSERT_TRUE(c.has_value());
  EXPECT_LE(c->hi - c->lo, 0.01);
  EXPECT_GT(f(c->lo), 120.0);
  EXPECT_LE(f(c->hi), 120.0);
  EXPECT_NEAR(c->mid(), 8.0, 0.005);
  EXPECT_LE(calls, 2 + 11 + 2);  // the two ends, log2(16 / 0.01) < 11 halvings, the two calls above
}

TEST(Bisection, AtTheTargetCountsAsBelowIt) {
  // f(8) == target exactly: 8 is an upper end of the bracket (f(hi) <= target), never a lower one.
  const auto f = [](double x) { return x < 8.0 ? 1.0 : (x == 8.0 ? 0.0 : -1.0); };
  const auto c = bisect_decreasing(f, 0.0, 16.0, 0.0, 1e-6);
  ASSERT_TRUE(c.has_value());
  EXPECT_LT(c->lo, 8.0);
  EXPECT_EQ(c->hi, 8.0);  // halving 16 lands on 8 at the first step
}

TEST(Bisection, NoisyFunctionKeepsItsBracketInvariant) {
  // Not monotone: a decreasing trend with a bump. The bracket still ends with f(lo) > target >= f(hi).
  const auto f = [](double x) { return 10.0 - x + 3.0 * std::sin(5.0 * x); };
  const auto c = bisect_decreasing(f, 0.0, 20.0, 5.0, 1e-3);
  ASSERT_TRUE(c.has_value());
  EXPECT_GT(f(c->lo), 5.0);
  EXPECT_LE(f(c->hi), 5.0);
  EXPECT_LE(c->hi - c->lo, 1e-3);
}

TEST(Bisection, StartsFromWhatIsKnown) {
  int calls = 0;
  const auto f = [&](double x) {
    ++calls;
    return 100.0 - x;  // 50 at 50
  };
  const auto cold = bisect_decreasing(f, 0.0, 100.0, 50.0, 1.0);
  const int cold_calls = calls;
  calls = 0;
  const auto warm = bisect_decreasing(f, 0.0, 100.0, 50.0, 1.0, {{40.0, 60.0}, {55.0, 45.0}, {30.0, 70.0}});
  ASSERT_TRUE(cold && warm);
  EXPECT_LT(calls, cold_calls);
  EXPECT_GE(warm->lo, 40.0);
  EXPECT_LE(warm->hi, 55.0);
  EXPECT_NEAR(warm->mid(), 50.0, 0.5);
  // A known value outside [lo, hi] does not move the bracket out of it.
  const auto outside = bisect_decreasing(f, 0.0, 100.0, 50.0, 1.0, {{-5.0, 105.0}, {150.0, -50.0}});
  ASSERT_TRUE(outside.has_value());
  EXPECT_GE(outside->lo, 0.0);
  EXPECT_LE(outside->hi, 100.0);
}

TEST(Bisection, RefusesWhatItCannotBracket) {
  const auto f = [](double x) { return 100.0 - x; };
  EXPECT_FALSE(bisect_decreasing(f, 0.0, 40.0, 50.0, 0.1));   // f(hi) = 60 > 50: the target lies beyond hi
  EXPECT_FALSE(bisect_decreasing(f, 60.0, 90.0, 50.0, 0.1));  // f(lo) = 40 <= 50: it lies before lo
  EXPECT_FALSE(bisect_decreasing(f, 50.0, 90.0, 50.0, 0.1));  // f(lo) == target is not above it
  EXPECT_FALSE(bisect_decreasing(f, 10.0, 10.0, 50.0, 0.1));
  EXPECT_FALSE(bisect_decreasing(f, 90.0, 10.0, 50.0, 0.1));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(bisect_decreasing(f, nan, 90.0, 50.0, 0.1));
  EXPECT_FALSE(bisect_decreasing(f, 0.0, inf, 50.0, 0.1));
  EXPECT_FALSE(bisect_decreasing(f, 0.0, 90.0, nan, 0.1));
  EXPECT_FALSE(bisect_decreasing(f, 0.0, 90.0, 50.0, 0.0));
  EXPECT_FALSE(bisect_decreasing(f, 0.0, 90.0, 50.0, -1.0));
  EXPECT_FALSE(bisect_decreasing(f, 0.0, 90.0, 50.0, nan));
}

TEST(Bisection, ATinyToleranceEndsAtTheResolutionOfDoubles) {
  const auto f = [](double x) { return 1.0 - x; };
  const auto c = bisect_decreasing(f, 0.0, 1.0, 0.5, std::numeric_limits<double>::denorm_min());
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->mid(), 0.5, 1e-15);
}

TEST(CalibrationSetup, SetsTheSearchSpeedTheArmAndTheFlow) {
  sim::MergeTrialSetup base;
  base.flow_veh_h = 300.0;
  const auto s = calibration_setup(base, {}, 7.5);
  EXPECT_EQ(s.params.drop_back_speed_delta_mps, 7.5);
  EXPECT_EQ(s.strategy, StrategyKind::rss);
  EXPECT_EQ(s.flow_veh_h, 1160.0);
  EXPECT_EQ(s.consent_probability, 0.0);
}

/// A small fit on real trials: 24 RSS trials at 1160 veh/h a value, a 150 s cap, a coarse tolerance (a few seconds
/// of CPU in all).
CalibrationSpec small_spec() {
  CalibrationSpec s;
  s.trials = 24;
  s.lo_mps = 0.5;
  s.hi_mps = 12.0;
  s.tolerance_mps = 1.0;
  return s;
}

sim::MergeTrialSetup small_base() {
  sim::MergeTrialSetup base;
  base.time_cap = from_seconds(150.0);
  return base;
}

TEST(Calibrate, FitsInsideItsBracketAndItsIntervalHoldsIt) {
  CalibrationSpec spec = small_spec();
  // The target between the means at the two ends, so that the bracket holds it whatever the draws.
  RunnerOptions options;
  options.threads = 2;
  std::vector<CalibrationEvaluation> seen;
  spec.anchor.mean_time_s = 1.0;  // below every mean: no fit
  const auto none = calibrate(small_base(), spec, options, [&](const auto& e) { seen.push_back(e); });
  EXPECT_FALSE(none.fit_mps.has_value());
  ASSERT_EQ(none.evaluations.size(), 2U);  // the two ends, nothing else
  EXPECT_EQ(seen.size(), 2U);
  const double at_lo = none.evaluations[0].time.mean_s, at_hi = none.evaluations[1].time.mean_s;
  ASSERT_GT(at_lo, at_hi) << "a faster search should find a gap sooner on the same trials";

  spec.anchor.mean_time_s = (at_lo + at_hi) / 2.0;
  const auto r = calibrate(small_base(), spec, options);
  ASSERT_TRUE(r.fit_mps.has_value());
  EXPECT_GT(*r.fit_mps, spec.lo_mps);
  EXPECT_LT(*r.fit_mps, spec.hi_mps);
  // The same trials at the ends as in the first run: common random numbers.
  EXPECT_EQ(r.evaluations[0].time.mean_s, at_lo);
  EXPECT_EQ(r.evaluations[1].time.mean_s, at_hi);
  EXPECT_EQ(r.at_fit.trials, 24U);
  if (r.interval_lo_mps) {
    EXPECT_LE(*r.interval_lo_mps, *r.fit_mps + spec.tolerance_mps);
  }
  if (r.interval_hi_mps) {
    EXPECT_GE(*r.interval_hi_mps, *r.fit_mps - spec.tolerance_mps);
  }
  // Each value ran once: the CSV has one row per value, sorted.
  const std::string csv = to_csv(r);
  EXPECT_EQ(csv.rfind("drop_back_mps,mean_s,ci95_s,capped_share,trials\n", 0), 0U);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), r.evaluations.size() + 1);
}

TEST(Calibrate, SameFitOnOneAndTwoThreads) {
  CalibrationSpec spec = small_spec();
  spec.trials = 12;
  spec.tolerance_mps = 2.0;
  spec.anchor.mean_time_s = 90.0;
  RunnerOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = calibrate(small_base(), spec, one);
  const auto b = calibrate(small_base(), spec, two);
  EXPECT_EQ(to_csv(a), to_csv(b));
  EXPECT_EQ(a.fit_mps, b.fit_mps);
}

}  // namespace
}  // namespace row::experiment
