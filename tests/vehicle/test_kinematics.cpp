/// @file
/// @brief Kinematics: the exact constant-acceleration step with speed held in [0, v_max], and the lateral move of A4.
///
/// Default limits: a in [-a_max,brake, a_max,accel] = [-6, 2] m/s^2, v in [0, v_max] = [0, 30] m/s,
/// lateral_duration_s = 4 s.

#include "row/vehicle/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace row {
namespace {

constexpr double kTolerance = 1e-9;  ///< Metres and m/s.
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const Params kParams{};

LongitudinalState at(double s, double v) { return LongitudinalState(s, v); }

void expect_state(const LongitudinalState& x, double s, double v) {
  EXPECT_NEAR(x(0), s, kTolerance) << "position";
  EXPECT_NEAR(x(1), v, kTolerance) << "speed";
}

// --- clamp_acceleration --------------------------------------------------------------------------------------------

TEST(ClampAcceleration, Limits) {
  EXPECT_EQ(clamp_acceleration(1.0, kParams), 1.0);
  EXPECT_EQ(clamp_acceleration(2.0, kParams), 2.0);
  EXPECT_EQ(clamp_acceleration(2.5, kParams), 2.0);
  EXPECT_EQ(clamp_acceleration(-6.0, kParams), -6.0);
  EXPECT_EQ(clamp_acceleration(-9.0, kParams), -6.0);
  EXPECT_EQ(clamp_acceleration(kInf, kParams), 2.0);
  EXPECT_EQ(clamp_acceleration(-kInf, kParams), -6.0);
  EXPECT_EQ(clamp_acceleration(kNaN, kParams), 0.0);
}

// --- advance: exact steps ------------------------------------------------------------------------------------------

TEST(Advance, ConstantSpeed) {
  // s = 0 + 20*0.1 = 2, v = 20
  expect_state(advance(at(0.0, 20.0), 0.0, 0.1, kParams), 2.0, 20.0);
}

TEST(Advance, Accelerating) {
  // s = 10 + 20*0.1 + 1*0.1^2/2 = 10 + 2 + 0.005 = 12.005, v = 20 + 1*0.1 = 20.1
  expect_state(advance(at(10.0, 20.0), 1.0, 0.1, kParams), 12.005, 20.1);
}

TEST(Advance, BrakingHard) {
  // s = 20*0.1 - 6*0.01/2 = 2 - 0.03 = 1.97, v = 20 - 0.6 = 19.4
  expect_state(advance(at(0.0, 20.0), -6.0, 0.1, kParams), 1.97, 19.4);
}

TEST(Advance, ZeroStepChangesNothing) { expect_state(advance(at(7.0, 12.0), 2.0, 0.0, kParams), 7.0, 12.0); }

TEST(Advance, AccelerationIsClampedToTheLimits) {
  // a = 5 -> 2: s = 20*1 + 2*1/2 = 21, v = 22
  expect_state(advance(at(0.0, 20.0), 5.0, 1.0, kParams), 21.0, 22.0);
  // a = -10 -> -6: s = 20*1 - 6/2 = 17, v = 14
  expect_state(advance(at(0.0, 20.0), -10.0, 1.0, kParams), 17.0, 14.0);
  // a = +inf -> 2 and -inf -> -6, as above
  expect_state(advance(at(0.0, 20.0), kInf, 1.0, kParams), 21.0, 22.0);
  expect_state(advance(at(0.0, 20.0), -kInf, 1.0, kParams), 17.0, 14.0);
}

TEST(Advance, NaNAccelerationIsTreatedAsZero) {
  // s = 20*0.1 = 2, v = 20
  expect_state(advance(at(0.0, 20.0), kNaN, 0.1, kParams), 2.0, 20.0);
}

TEST(Advance, StopsWithinTheStep) {
  // v0 = 1, a = -6, dt = 1: stops at t = 1/6 s; s = v0^2/(2*6) = 1/12 = 0.083333, v = 0 (no reversing)
  expect_state(advance(at(0.0, 1.0), -6.0, 1.0, kParams), 1.0 / 12.0, 0.0);
  // v0 = 3, a = -2, dt = 2: stops at t = 1.5 s; s = 100 + 9/4 = 102.25
  expect_state(advance(at(100.0, 3.0), -2.0, 2.0, kParams), 102.25, 0.0);
  // v0 = 30, a = -6, dt = 10: stops at t = 5 s; s = 900/12 = 75
  expect_state(advance(at(0.0, 30.0), -6.0, 10.0, kParams), 75.0, 0.0);
}

TEST(Advance, StopsExactlyAtTheEndOfTheStep) {
  // v0 + a dt = 2 - 2*1 = 0 exactly: s = 2*1 - 2/2 = 1 = v0^2/(2a) = 4/4, v = 0
  const LongitudinalState x = advance(at(0.0, 2.0), -2.0, 1.0, kParams);
  EXPECT_EQ(x(1), 0.0);
  EXPECT_NEAR(x(0), 1.0, kTolerance);
}

TEST(Advance, AtRestBrakingStaysPut) {
  // v0 = 0, a = -2: no motion at all, position never decreases
  const LongitudinalState x = advance(at(5.0, 0.0), -2.0, 0.1, kParams);
  EXPECT_EQ(x(0), 5.0);
  EXPECT_EQ(x(1), 0.0);
}

TEST(Advance, ReachesVmaxWithinTheStep) {
  // v0 = 29, a = 2, dt = 1: reaches 30 at t = 0.5 s; s = 29*0.5 + 2*0.25/2 + 30*0.5 = 14.5 + 0.25 + 15 = 29.75
  expect_state(advance(at(0.0, 29.0), 2.0, 1.0, kParams), 29.75, 30.0);
}

TEST(Advance, AtVmaxAcceleratingHoldsVmax) {
  // v0 = 30, a = 2: s = 30*0.1 = 3, v = 30
  const LongitudinalState x = advance(at(0.0, 30.0), 2.0, 0.1, kParams);
  EXPECT_NEAR(x(0), 3.0, kTolerance);
  EXPECT_EQ(x(1), 30.0);
}

TEST(Advance, ReachesVmaxExactlyAtTheEndOfTheStep) {
  // v0 + a dt = 28 + 2*1 = 30 exactly: s = 28 + 1 = 29, v = 30
  const LongitudinalState x = advance(at(0.0, 28.0), 2.0, 1.0, kParams);
  EXPECT_EQ(x(1), 30.0);
  EXPECT_NEAR(x(0), 29.0, kTolerance);
}

TEST(Advance, InitialSpeedOutsideTheLimitsIsClampedFirst) {
  // v0 = 35 -> 30: s = 30*1 = 30, v = 30
  expect_state(advance(at(0.0, 35.0), 0.0, 1.0, kParams), 30.0, 30.0);
  // v0 = -5 -> 0: s = 0, v = 0
  expect_state(advance(at(0.0, -5.0), 0.0, 1.0, kParams), 0.0, 0.0);
}

TEST(Advance, UsesTheParamsLimits) {
  Params p;
  p.v_max_mps = 20.0;
  p.a_max_accel_mps2 = 4.0;
  // v0 = 18, a = 10 -> 4: reaches 20 at t = 0.5 s; s = 18*0.5 + 4*0.25/2 + 20*0.5 = 9 + 0.5 + 10 = 19.5
  expect_state(advance(at(0.0, 18.0), 10.0, 1.0, p), 19.5, 20.0);
}

TEST(Advance, TenSmallStepsEqualOneLargeStep) {
  // a = 1 from v0 = 20 over 1 s: s = 20 + 0.5 = 20.5, v = 21, whether in one step or ten.
  LongitudinalState x = at(0.0, 20.0);
  for (int i = 0; i < 10; ++i) x = advance(x, 1.0, 0.1, kParams);
  expect_state(x, 20.5, 21.0);
  expect_state(advance(at(0.0, 20.0), 1.0, 1.0, kParams), 20.5, 21.0);
}

// The closed form, written independently: constant a until a speed bound, then the bound.
LongitudinalState closed_form(double s0, double v0, double a, double dt, double v_max) {
  if (a < 0.0 && v0 + a * dt < 0.0) return at(s0 + v0 * v0 / (2.0 * -a), 0.0);
  if (a > 0.0 && v0 + a * dt > v_max) {
    const double t = (v_max - v0) / a;
    return at(s0 + v0 * t + a * t * t / 2.0 + v_max * (dt - t), v_max);
  }
  return at(s0 + v0 * dt + a * dt * dt / 2.0, v0 + a * dt);
}

TEST(Advance, SweepAgainstClosedForm) {
  for (int i = 0; i <= 60; ++i) {
    const double v0 = 0.5 * i;
    for (const double a : {-6.0, -4.0, -2.0, -0.5, 0.0, 0.5, 1.0, 2.0}) {
      for (const double dt : {0.1, 1.0, 3.0}) {
        const LongitudinalState x = advance(at(100.0, v0), a, dt, kParams);
        const LongitudinalState expected = closed_form(100.0, v0, a, dt, 30.0);
        ASSERT_NEAR(x(0), expected(0), kTolerance) << "v0 = " << v0 << ", a = " << a << ", dt = " << dt;
        ASSERT_NEAR(x(1), expected(1), kTolerance) << "v0 = " << v0 << ", a = " << a << ", dt = " << dt;
        ASSERT_GE(x(1), 0.0);
        ASSERT_LE(x(1), 30.0);
        ASSERT_GE(x(0), 100.0) << "position never decreases";
      }
    }
  }
}

// --- advance_lateral and occupies (A4) ---------------------------------------------------------------------------

/// A vehicle in lane 1 that has just been told to move to lane 2.
LateralState starting_move() {
  LateralState s;
  s.lane = 1;
  s.target_lane = 2;
  return s;
}

TEST(AdvanceLateral, NotMovingStaysPut) {
  LateralState s;
  s.lane = 1;
  s.target_lane = 1;
  const LateralState after = advance_lateral(s, 0.1, kParams);
  EXPECT_EQ(after.lane, 1);
  EXPECT_EQ(after.target_lane, 1);
  EXPECT_EQ(after.progress, 0.0);
  EXPECT_FALSE(after.moving());
}

TEST(AdvanceLateral, FortyStepsOfATenthTakeFourSeconds) {
  // lateral_duration_s = 4 s, dt = 0.1 s: progress 0.025 a step, the lane changes at step 40 exactly.
  LateralState s = starting_move();
  for (int step = 1; step <= 39; ++step) {
    s = advance_lateral(s, 0.1, kParams);
    ASSERT_TRUE(s.moving()) << "step " << step;
    ASSERT_EQ(s.lane, 1) << "step " << step;
    ASSERT_NEAR(s.progress, 0.025 * step, kTolerance) << "step " << step;
  }
  s = advance_lateral(s, 0.1, kParams);  // step 40
  EXPECT_FALSE(s.moving());
  EXPECT_EQ(s.lane, 2);
  EXPECT_EQ(s.target_lane, 2);
  EXPECT_EQ(s.progress, 0.0);
}

TEST(AdvanceLateral, StepCountFollowsTheDuration) {
  struct Row {
    double duration_s;
    double dt_s;
    int steps;
  };
  // steps = duration / dt: 4/0.1 = 40, 4/0.05 = 80, 3/0.1 = 30, 2.5/0.1 = 25, 4/0.3 = 13.33 -> 14
  for (const Row& r :
       {Row{4.0, 0.1, 40}, Row{4.0, 0.05, 80}, Row{3.0, 0.1, 30}, Row{2.5, 0.1, 25}, Row{4.0, 0.3, 14}}) {
    Params p;
    p.lateral_duration_s = r.duration_s;
    LateralState s = starting_move();
    int steps = 0;
    while (s.moving() && steps < 1000) {
      s = advance_lateral(s, r.dt_s, p);
      ++steps;
    }
    EXPECT_EQ(steps, r.steps) << "duration " << r.duration_s << " s, dt " << r.dt_s << " s";
    EXPECT_EQ(s.lane, 2);
  }
}

TEST(AdvanceLateral, OccupiesBothLanesDuringTheMove) {
  LateralState s = starting_move();
  // Before the first step: already moving, so already in both lanes (A4).
  EXPECT_TRUE(occupies(s, 1));
  EXPECT_TRUE(occupies(s, 2));
  for (int step = 1; step <= 39; ++step) {
    s = advance_lateral(s, 0.1, kParams);
    ASSERT_TRUE(occupies(s, 1)) << "step " << step;
    ASSERT_TRUE(occupies(s, 2)) << "step " << step;
    ASSERT_FALSE(occupies(s, 0));
    ASSERT_FALSE(occupies(s, 3));
  }
  s = advance_lateral(s, 0.1, kParams);
  EXPECT_FALSE(occupies(s, 1));
  EXPECT_TRUE(occupies(s, 2));
}

TEST(AdvanceLateral, ReturnsToTheOriginLane) {
  // 20 steps out (progress 0.5), then a return at normal speed takes 20 steps back.
  LateralState s = starting_move();
  for (int i = 0; i < 20; ++i) s = advance_lateral(s, 0.1, kParams);
  ASSERT_NEAR(s.progress, 0.5, kTolerance);
  s.returning = true;
  for (int step = 1; step <= 19; ++step) {
    s = advance_lateral(s, 0.1, kParams);
    ASSERT_TRUE(s.moving()) << "return step " << step;
    ASSERT_TRUE(occupies(s, 1));
    ASSERT_TRUE(occupies(s, 2)) << "still partly in the target lane while returning (A4)";
    ASSERT_NEAR(s.progress, 0.5 - 0.025 * step, kTolerance);
  }
  s = advance_lateral(s, 0.1, kParams);  // return step 20
  EXPECT_FALSE(s.moving());
  EXPECT_EQ(s.lane, 1);
  EXPECT_EQ(s.target_lane, 1);
  EXPECT_EQ(s.progress, 0.0);
  EXPECT_FALSE(s.returning);
  EXPECT_TRUE(occupies(s, 1));
  EXPECT_FALSE(occupies(s, 2));
}

TEST(AdvanceLateral, ReturnSpeedupShortensTheReturn) {
  // From progress 0.5, return_speedup = 2: 0.05 a step, 10 steps.
  LateralState s = starting_move();
  for (int i = 0; i < 20; ++i) s = advance_lateral(s, 0.1, kParams);
  s.returning = true;
  int steps = 0;
  while (s.moving() && steps < 1000) {
    s = advance_lateral(s, 0.1, kParams, 2.0);
    ++steps;
  }
  EXPECT_EQ(steps, 10);
  EXPECT_EQ(s.lane, 1);
}

TEST(AdvanceLateral, ReturnRightAfterTheStart) {
  // One step out (0.025), then back: one step at normal speed ends the move in the origin lane.
  LateralState s = advance_lateral(starting_move(), 0.1, kParams);
  s.returning = true;
  s = advance_lateral(s, 0.1, kParams);
  EXPECT_FALSE(s.moving());
  EXPECT_EQ(s.lane, 1);
}

TEST(AdvanceLateral, MovesTowardsALowerLaneIndexToo) {
  LateralState s;
  s.lane = 2;
  s.target_lane = 1;
  for (int i = 0; i < 39; ++i) s = advance_lateral(s, 0.1, kParams);
  EXPECT_EQ(s.lane, 2);
  EXPECT_TRUE(occupies(s, 1));
  EXPECT_TRUE(occupies(s, 2));
  s = advance_lateral(s, 0.1, kParams);
  EXPECT_EQ(s.lane, 1);
  EXPECT_FALSE(s.moving());
}

TEST(Occupies, OwnLaneOnlyWhenNotMoving) {
  LateralState s;
  s.lane = 3;
  s.target_lane = 3;
  EXPECT_TRUE(occupies(s, 3));
  EXPECT_FALSE(occupies(s, 2));
  EXPECT_FALSE(occupies(s, 4));
}

}  // namespace
}  // namespace row
