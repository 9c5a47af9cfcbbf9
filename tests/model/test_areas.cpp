/// @file
/// @brief The right-of-way areas (Eq 1-1, 1-2, 4, 5, 6, 7), the RSS distances and Eq 10, against hand-computed values
/// and against the closed forms written out again here, independently of src/model/areas.cpp.
///
/// Default parameters (Section 5.1): a_min,brake = 2, a_max,brake = 6, a_max,accel = 2 m/s^2, rho = 0.1 s,
/// rho_human = 1 s, v_max = 30 m/s. So a_brake(v) = 2 + v / 30 * 4 (Eq 1-2) and v_l^2 / (2 a_max,brake) = v_l^2 / 12.

#include "row/model/areas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace row {
namespace {

constexpr double kTolerance = 1e-9;      ///< For hand-computed values (metres, m/s^2, seconds).
constexpr double kHandTolerance = 1e-4;  ///< For values written with 4 decimals in a comment.
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// --- The closed forms, written independently of the code under test, with the paper's literal defaults ----------

constexpr double kAMinBrake = 2.0;
constexpr double kAMaxBrake = 6.0;
constexpr double kAMaxAccel = 2.0;
constexpr double kRho = 0.1;
constexpr double kRhoHuman = 1.0;
constexpr double kVMax = 30.0;

double plus(double x) { return x > 0.0 ? x : 0.0; }

// Eq 1-2
double eq1_2(double v_f) { return kAMinBrake + v_f / kVMax * (kAMaxBrake - kAMinBrake); }
// Eq 1-1
double eq1_1(double v_l, double v_f, double rho) {
  return plus(v_f * rho + v_f * v_f / (2.0 * eq1_2(v_f)) - v_l * v_l / (2.0 * kAMaxBrake));
}
// Eq 7
double eq7(double v_ego, double v_f2) {
  const double v_reacted = v_f2 + kAMaxAccel * kRhoHuman;
  return plus(v_f2 * kRhoHuman + kAMaxAccel * kRhoHuman * kRhoHuman / 2.0 + v_reacted * v_reacted / (2.0 * kAMinBrake) -
              v_ego * v_ego / (2.0 * kAMaxBrake));
}
// RSS safe longitudinal distance
double rss(double v_front, double v_rear, double rho) {
  const double v_reacted = v_rear + kAMaxAccel * rho;
  return plus(v_rear * rho + kAMaxAccel * rho * rho / 2.0 + v_reacted * v_reacted / (2.0 * kAMinBrake) -
              v_front * v_front / (2.0 * kAMaxBrake));
}
// Eq 10
double eq10(double v_ego, double v_f2, double t_merging, double a_f2) {
  const double room = (v_ego - v_f2) * t_merging + eq1_1(v_ego, v_f2, kRhoHuman);
  if (room <= 0.0) return 0.0;
  return plus(std::sqrt(room / a_f2) - kRho);
}

/// The speed grid of the sweeps: 0, 0.5, ..., 30 m/s (61 values, each exact in binary).
std::vector<double> speed_grid() {
  std::vector<double> v;
  for (int i = 0; i <= 60; ++i) v.push_back(0.5 * i);
  return v;
}

// --- Eq 1-2: braking_deceleration ----------------------------------------------------------------------------------

TEST(BrakingDeceleration, HandValues) {
  const Params p;
  // v = 0:  2 + 0/30 * 4 = 2 (a_min,brake)
  ASSERT_NEAR(*braking_deceleration(0.0, p), 2.0, kTolerance);
  // v = 15: 2 + 15/30 * 4 = 4
  ASSERT_NEAR(*braking_deceleration(15.0, p), 4.0, kTolerance);
  // v = 20: 2 + 20/30 * 4 = 4.6667
  ASSERT_NEAR(*braking_deceleration(20.0, p), 14.0 / 3.0, kTolerance);
  // v = 30 = v_max: 2 + 30/30 * 4 = 6 (a_max,brake)
  ASSERT_NEAR(*braking_deceleration(30.0, p), 6.0, kTolerance);
}

TEST(BrakingDeceleration, ExactAtTheEnds) {
  const Params p;
  EXPECT_EQ(*braking_deceleration(0.0, p), p.a_min_brake_mps2);
  EXPECT_EQ(*braking_deceleration(p.v_max_mps, p), p.a_max_brake_mps2);
}

TEST(BrakingDeceleration, SweepAgainstClosedForm) {
  const Params p;
  for (const double v : speed_grid()) {
    const auto a = braking_deceleration(v, p);
    ASSERT_TRUE(a.has_value()) << "v = " << v;
    ASSERT_NEAR(*a, eq1_2(v), kTolerance) << "v = " << v;
  }
}

TEST(BrakingDeceleration, UsesTheParams) {
  Params p;
  p.a_min_brake_mps2 = 3.0;
  p.a_max_brake_mps2 = 9.0;
  p.v_max_mps = 40.0;
  // v = 20: 3 + 20/40 * (9 - 3) = 6
  ASSERT_NEAR(*braking_deceleration(20.0, p), 6.0, kTolerance);
}

// --- Eq 1-1: forbidden_area ------------------------------------------------------------------------------------------

TEST(ForbiddenArea, HandValues) {
  const Params p;
  // F(l,f) at v_l = 20, v_f = 20, rho = 0.1: a_brake = 4.6667; 20*0.1 + 400/9.3333 - 400/12
  //   = 2 + 42.8571 - 33.3333 = 11.5238
  ASSERT_NEAR(*forbidden_area(20.0, 20.0, 0.1, p), 11.5238, kHandTolerance);
  ASSERT_NEAR(*forbidden_area(20.0, 20.0, 0.1, p), 2.0 + 300.0 / 7.0 - 100.0 / 3.0, kTolerance);
  // v_l = 20, v_f = 20, rho = 1: 20 + 42.8571 - 33.3333 = 29.5238
  ASSERT_NEAR(*forbidden_area(20.0, 20.0, 1.0, p), 20.0 + 300.0 / 7.0 - 100.0 / 3.0, kTolerance);
  // v_l = 0, v_f = 30, rho = 0.1: a_brake = 6; 3 + 900/12 - 0 = 78
  ASSERT_NEAR(*forbidden_area(0.0, 30.0, 0.1, p), 78.0, kTolerance);
  // rho = 0: v_l = 15, v_f = 15: a_brake = 4; 0 + 225/8 - 225/12 = 28.125 - 18.75 = 9.375
  ASSERT_NEAR(*forbidden_area(15.0, 15.0, 0.0, p), 9.375, kTolerance);
}

TEST(ForbiddenArea, ClipsAtZero) {
  const Params p;
  // [.]^+ : v_l = 30, v_f = 10, rho = 0.1: a_brake = 3.3333; 1 + 100/6.6667 - 900/12 = 1 + 15 - 75 = -59 -> 0
  EXPECT_EQ(*forbidden_area(30.0, 10.0, 0.1, p), 0.0);
  // Both at rest: 0 + 0 - 0 = 0
  EXPECT_EQ(*forbidden_area(0.0, 0.0, 0.1, p), 0.0);
  // Follower at rest, leader at v_max: 0 + 0 - 75 -> 0
  EXPECT_EQ(*forbidden_area(30.0, 0.0, 1.0, p), 0.0);
}

TEST(ForbiddenArea, UsesTheParams) {
  Params p;
  p.a_min_brake_mps2 = 3.0;
  p.a_max_brake_mps2 = 9.0;
  p.v_max_mps = 40.0;
  // v_l = 10, v_f = 20, rho = 0.5: a_f,brake = 3 + 20/40 * 6 = 6; 20*0.5 + 400/12 - 100/18
  //   = 10 + 33.3333 - 5.5556 = 37.7778
  ASSERT_NEAR(*forbidden_area(10.0, 20.0, 0.5, p), 10.0 + 100.0 / 3.0 - 50.0 / 9.0, kTolerance);
  // 35 m/s is a valid speed when v_max = 40: a_f,brake = 3 + 35/40 * 6 = 8.25;
  //   35*0.5 + 1225/16.5 - 0 = 17.5 + 74.2424 = 91.7424
  ASSERT_NEAR(*forbidden_area(0.0, 35.0, 0.5, p), 17.5 + 1225.0 / 16.5, kTolerance);
}

TEST(ForbiddenArea, SweepAgainstClosedForm) {
  const Params p;
  for (const double rho : {0.0, 0.1, 1.0}) {
    for (const double v_l : speed_grid()) {
      for (const double v_f : speed_grid()) {
        const auto f = forbidden_area(v_l, v_f, rho, p);
        ASSERT_TRUE(f.has_value()) << "v_l = " << v_l << ", v_f = " << v_f;
        ASSERT_NEAR(*f, eq1_1(v_l, v_f, rho), kTolerance) << "v_l = " << v_l << ", v_f = " << v_f << ", rho = " << rho;
        ASSERT_GE(*f, 0.0);
      }
    }
  }
}

// --- Eq 4 and Eq 5: forbidden_l1, forbidden_l2 (the ego follows with rho) -------------------------------------------

TEST(ForbiddenL1, HandValues) {
  const Params p;
  // F(l1,ego) at v_ego = 20, v_l1 = 20: a_brake = 4.6667; 20*0.1 + 400/9.3333 - 400/12 = 11.5238
  ASSERT_NEAR(*forbidden_l1(20.0, 20.0, p), 11.5238, kHandTolerance);
  // v_ego = 20, v_l1 = 10: 2 + 42.8571 - 100/12 = 2 + 42.8571 - 8.3333 = 36.5238
  ASSERT_NEAR(*forbidden_l1(20.0, 10.0, p), 2.0 + 300.0 / 7.0 - 100.0 / 12.0, kTolerance);
  // v_ego = 30 = v_max, v_l1 = 0: a_brake = 6; 3 + 900/12 - 0 = 78
  ASSERT_NEAR(*forbidden_l1(30.0, 0.0, p), 78.0, kTolerance);
  // v_ego = 25, v_l1 = 25: a_brake = 2 + 25/30*4 = 5.3333; 2.5 + 625/10.6667 - 625/12
  //   = 2.5 + 58.5938 - 52.0833 = 9.0104
  ASSERT_NEAR(*forbidden_l1(25.0, 25.0, p), 2.5 + 58.59375 - 625.0 / 12.0, kTolerance);
}

TEST(ForbiddenL1, ClipsAtZeroWhenTheLeaderIsMuchFaster) {
  const Params p;
  // v_ego = 10, v_l1 = 20: a_brake = 3.3333; 1 + 100/6.6667 - 400/12 = 1 + 15 - 33.3333 = -17.3333 -> 0
  EXPECT_EQ(*forbidden_l1(10.0, 20.0, p), 0.0);
  // v_ego = 0: 0 + 0 - v_l1^2/12 <= 0 -> 0 for every leader speed
  for (const double v_l1 : speed_grid()) EXPECT_EQ(*forbidden_l1(0.0, v_l1, p), 0.0) << "v_l1 = " << v_l1;
}

TEST(ForbiddenL2, HandValues) {
  const Params p;
  // F(l2,ego) at v = 20,20: a_brake = 2 + 20/30*4 = 4.6667; 20*0.1 + 400/9.3333 - 400/12 = 11.5238
  ASSERT_NEAR(*forbidden_l2(20.0, 20.0, p), 11.5238, kHandTolerance);
  ASSERT_NEAR(*forbidden_l2(20.0, 20.0, p), 2.0 + 300.0 / 7.0 - 100.0 / 3.0, kTolerance);
  // v_ego = 30 = v_max, v_l2 = 30: 3 + 900/12 - 900/12 = 3 (only the reaction distance remains)
  ASSERT_NEAR(*forbidden_l2(30.0, 30.0, p), 3.0, kTolerance);
  // v_ego = 0, v_l2 = 0: 0
  EXPECT_EQ(*forbidden_l2(0.0, 0.0, p), 0.0);
  // v_ego = 10, v_l2 = 30: 1 + 15 - 75 = -59 -> 0
  EXPECT_EQ(*forbidden_l2(10.0, 30.0, p), 0.0);
}

TEST(ForbiddenL1L2, SweepAgainstClosedForm) {
  const Params p;
  for (const double v_ego : speed_grid()) {
    for (const double v_l : speed_grid()) {
      ASSERT_NEAR(*forbidden_l1(v_ego, v_l, p), eq1_1(v_l, v_ego, kRho), kTolerance)
          << "v_ego = " << v_ego << ", v_l1 = " << v_l;
      ASSERT_NEAR(*forbidden_l2(v_ego, v_l, p), eq1_1(v_l, v_ego, kRho), kTolerance)
          << "v_ego = " << v_ego << ", v_l2 = " << v_l;
      // Eq 4 and Eq 5 are the same formula (the ego follows either leader with rho).
      ASSERT_EQ(*forbidden_l1(v_ego, v_l, p), *forbidden_l2(v_ego, v_l, p));
    }
  }
}

TEST(ForbiddenL1L2, GrowWithTheEgoSpeedAndShrinkWithTheLeaderSpeed) {
  const Params p;
  const auto grid = speed_grid();
  for (const double v_l : grid) {
    for (std::size_t i = 1; i < grid.size(); ++i) {
      const double before = *forbidden_l2(grid[i - 1], v_l, p);
      const double after = *forbidden_l2(grid[i], v_l, p);
      ASSERT_GE(after, before) << "v_ego " << grid[i - 1] << " -> " << grid[i] << ", v_l2 = " << v_l;
      if (before > 0.0) {
        ASSERT_GT(after, before);
      }
    }
  }
  for (const double v_ego : grid) {
    for (std::size_t i = 1; i < grid.size(); ++i) {
      const double before = *forbidden_l1(v_ego, grid[i - 1], p);
      const double after = *forbidden_l1(v_ego, grid[i], p);
      ASSERT_LE(after, before) << "v_l1 " << grid[i - 1] << " -> " << grid[i] << ", v_ego = " << v_ego;
      if (after > 0.0) {
        ASSERT_LT(after, before);
      }
    }
  }
}

// --- Eq 6: forbidden_f2 (f2 follows the ego with rho_human)
// -----------------------------------------------------------

TEST(ForbiddenF2, HandValues) {
  const Params p;
  // F(f2,ego) at v_ego = 20, v_f2 = 20: a_brake = 4.6667; 20*1 + 400/9.3333 - 400/12 = 20 + 42.8571 - 33.3333
  //   = 29.5238
  ASSERT_NEAR(*forbidden_f2(20.0, 20.0, p), 29.5238, kHandTolerance);
  ASSERT_NEAR(*forbidden_f2(20.0, 20.0, p), 20.0 + 300.0 / 7.0 - 100.0 / 3.0, kTolerance);
  // v = 15,15: a_brake = 4; 15 + 225/8 - 225/12 = 15 + 28.125 - 18.75 = 24.375
  ASSERT_NEAR(*forbidden_f2(15.0, 15.0, p), 24.375, kTolerance);
  // v_ego = 0, v_f2 = 30 = v_max: a_brake = 6; 30 + 900/12 - 0 = 105
  ASSERT_NEAR(*forbidden_f2(0.0, 30.0, p), 105.0, kTolerance);
  // v_ego = 30, v_f2 = 30: 30 + 75 - 75 = 30
  ASSERT_NEAR(*forbidden_f2(30.0, 30.0, p), 30.0, kTolerance);
  // v_ego = 10, v_f2 = 20: 20 + 42.8571 - 100/12 = 54.5238
  ASSERT_NEAR(*forbidden_f2(10.0, 20.0, p), 20.0 + 300.0 / 7.0 - 100.0 / 12.0, kTolerance);
}

TEST(ForbiddenF2, ClipsAtZeroWhenTheEgoIsMuchFaster) {
  const Params p;
  // v_ego = 30, v_f2 = 10: a_brake = 3.3333; 10 + 100/6.6667 - 900/12 = 10 + 15 - 75 = -50 -> 0
  EXPECT_EQ(*forbidden_f2(30.0, 10.0, p), 0.0);
  // v_ego = 25, v_f2 = 15: a_brake = 4; 15 + 225/8 - 625/12 = 15 + 28.125 - 52.0833 = -8.9583 -> 0
  EXPECT_EQ(*forbidden_f2(25.0, 15.0, p), 0.0);
  // v_f2 = 0: 0 + 0 - v_ego^2/12 <= 0 -> 0
  EXPECT_EQ(*forbidden_f2(0.0, 0.0, p), 0.0);
  EXPECT_EQ(*forbidden_f2(30.0, 0.0, p), 0.0);
}

TEST(ForbiddenF2, SweepAgainstClosedForm) {
  const Params p;
  for (const double v_ego : speed_grid()) {
    for (const double v_f2 : speed_grid()) {
      ASSERT_NEAR(*forbidden_f2(v_ego, v_f2, p), eq1_1(v_ego, v_f2, kRhoHuman), kTolerance)
          << "v_ego = " << v_ego << ", v_f2 = " << v_f2;
    }
  }
}

TEST(ForbiddenF2, GrowsWithVf2AndShrinksWithVego) {
  const Params p;
  const auto grid = speed_grid();
  for (const double v_ego : grid) {
    for (std::size_t i = 1; i < grid.size(); ++i) {
      const double before = *forbidden_f2(v_ego, grid[i - 1], p);
      const double after = *forbidden_f2(v_ego, grid[i], p);
      ASSERT_GE(after, before) << "v_f2 " << grid[i - 1] << " -> " << grid[i] << ", v_ego = " << v_ego;
      if (before > 0.0) {
        ASSERT_GT(after, before);
      }
    }
  }
  for (const double v_f2 : grid) {
    for (std::size_t i = 1; i < grid.size(); ++i) {
      const double before = *forbidden_f2(grid[i - 1], v_f2, p);
      const double after = *forbidden_f2(grid[i], v_f2, p);
      ASSERT_LE(after, before) << "v_ego " << grid[i - 1] << " -> " << grid[i] << ", v_f2 = " << v_f2;
      if (after > 0.0) {
        ASSERT_LT(after, before);
      }
    }
  }
}

// --- Eq 7: negotiable_boundary_f2, and N = Eq 7 - Eq 6
// -----------------------------------------------------------------

TEST(NegotiableBoundaryF2, HandValues) {
  const Params p;
  // F+N at v_ego = 20, v_f2 = 20: 20*1 + 2*1/2 + (20 + 2*1)^2/(2*2) - 400/12 = 20 + 1 + 484/4 - 33.3333
  //   = 20 + 1 + 121 - 33.3333 = 108.6667
  ASSERT_NEAR(*negotiable_boundary_f2(20.0, 20.0, p), 108.6667, kHandTolerance);
  ASSERT_NEAR(*negotiable_boundary_f2(20.0, 20.0, p), 142.0 - 100.0 / 3.0, kTolerance);
  // v = 0,0: 0 + 1 + 2^2/4 - 0 = 2
  ASSERT_NEAR(*negotiable_boundary_f2(0.0, 0.0, p), 2.0, kTolerance);
  // v = 15,15: 15 + 1 + 17^2/4 - 225/12 = 15 + 1 + 72.25 - 18.75 = 69.5
  ASSERT_NEAR(*negotiable_boundary_f2(15.0, 15.0, p), 69.5, kTolerance);
  // v = 30,30 (v_max): 30 + 1 + 32^2/4 - 900/12 = 30 + 1 + 256 - 75 = 212
  ASSERT_NEAR(*negotiable_boundary_f2(30.0, 30.0, p), 212.0, kTolerance);
  // v_ego = 10, v_f2 = 20: 20 + 1 + 121 - 100/12 = 133.6667
  ASSERT_NEAR(*negotiable_boundary_f2(10.0, 20.0, p), 142.0 - 100.0 / 12.0, kTolerance);
}

TEST(NegotiableBoundaryF2, ClipsAtZero) {
  const Params p;
  // v_ego = 30, v_f2 = 0: 0 + 1 + 4/4 - 900/12 = 2 - 75 = -73 -> 0
  EXPECT_EQ(*negotiable_boundary_f2(30.0, 0.0, p), 0.0);
  // v_ego = 30, v_f2 = 5: 5 + 1 + 49/4 - 75 = 18.25 - 75 -> 0
  EXPECT_EQ(*negotiable_boundary_f2(30.0, 5.0, p), 0.0);
}

TEST(NegotiableBoundaryF2, SweepAgainstClosedForm) {
  const Params p;
  for (const double v_ego : speed_grid()) {
    for (const double v_f2 : speed_grid()) {
      ASSERT_NEAR(*negotiable_boundary_f2(v_ego, v_f2, p), eq7(v_ego, v_f2), kTolerance)
          << "v_ego = " << v_ego << ", v_f2 = " << v_f2;
    }
  }
}

TEST(NegotiableBoundaryF2, GrowsWithVf2AndShrinksWithVego) {
  const Params p;
  const auto grid = speed_grid();
  for (const double v_ego : grid) {
    for (std::size_t i = 1; i < grid.size(); ++i) {
      ASSERT_GE(*negotiable_boundary_f2(v_ego, grid[i], p), *negotiable_boundary_f2(v_ego, grid[i - 1], p))
          << "v_f2 " << grid[i - 1] << " -> " << grid[i] << ", v_ego = " << v_ego;
    }
  }
  for (const double v_f2 : grid) {
    for (std::size_t i = 1; i < grid.size(); ++i) {
      ASSERT_LE(*negotiable_boundary_f2(grid[i], v_f2, p), *negotiable_boundary_f2(grid[i - 1], v_f2, p))
          << "v_ego " << grid[i - 1] << " -> " << grid[i] << ", v_f2 = " << v_f2;
    }
  }
}

TEST(NegotiableBoundaryF2, IsNeverInsideTheForbiddenArea) {
  // Eq 7 >= Eq 6 for every pair: before clipping, Eq 7 - Eq 6 = a rho_h^2/2 + (v+a rho_h)^2/(2 a_min) - v^2/(2 a_f)
  // > 0 since a_min <= a_f; clipping both keeps the order.
  const Params p;
  for (const double v_ego : speed_grid()) {
    for (const double v_f2 : speed_grid()) {
      ASSERT_GE(*negotiable_boundary_f2(v_ego, v_f2, p), *forbidden_f2(v_ego, v_f2, p))
          << "v_ego = " << v_ego << ", v_f2 = " << v_f2;
    }
  }
}

TEST(NegotiableAreaF2, HandValues) {
  const Params p;
  // N at 20,20 = 108.6667 - 29.5238 = 79.1429
  ASSERT_NEAR(*negotiable_area_f2(20.0, 20.0, p), 79.1429, kHandTolerance);
  ASSERT_NEAR(*negotiable_area_f2(20.0, 20.0, p), (142.0 - 100.0 / 3.0) - (20.0 + 300.0 / 7.0 - 100.0 / 3.0),
              kTolerance);
  // N at 15,15 = 69.5 - 24.375 = 45.125
  ASSERT_NEAR(*negotiable_area_f2(15.0, 15.0, p), 45.125, kTolerance);
  // N at 0,0 = 2 - 0 = 2
  ASSERT_NEAR(*negotiable_area_f2(0.0, 0.0, p), 2.0, kTolerance);
  // N at 30,30 = 212 - 30 = 182
  ASSERT_NEAR(*negotiable_area_f2(30.0, 30.0, p), 182.0, kTolerance);
  // Both clipped: v_ego = 30, v_f2 = 0: 0 - 0 = 0
  EXPECT_EQ(*negotiable_area_f2(30.0, 0.0, p), 0.0);
}

TEST(NegotiableAreaF2, SweepIsEq7MinusEq6) {
  const Params p;
  for (const double v_ego : speed_grid()) {
    for (const double v_f2 : speed_grid()) {
      const double n = *negotiable_area_f2(v_ego, v_f2, p);
      ASSERT_NEAR(n, eq7(v_ego, v_f2) - eq1_1(v_ego, v_f2, kRhoHuman), kTolerance)
          << "v_ego = " << v_ego << ", v_f2 = " << v_f2;
      ASSERT_GE(n, 0.0);
    }
  }
}

// --- RSS safe distances ---------------------------------------------------------------------------------------------

TEST(RssSafeDistance, HandValues) {
  const Params p;
  // v_front = 20, v_rear = 20, rho = 0.1: 2 + 2*0.01/2 + (20 + 0.2)^2/4 - 400/12 = 2 + 0.01 + 102.01 - 33.3333
  //   = 70.6867
  ASSERT_NEAR(*rss_safe_distance(20.0, 20.0, 0.1, p), 70.6867, kHandTolerance);
  ASSERT_NEAR(*rss_safe_distance(20.0, 20.0, 0.1, p), 104.02 - 100.0 / 3.0, kTolerance);
  // v_front = 0, v_rear = 0, rho = 0.1: 0 + 0.01 + 0.2^2/4 - 0 = 0.01 + 0.01 = 0.02
  ASSERT_NEAR(*rss_safe_distance(0.0, 0.0, 0.1, p), 0.02, kTolerance);
  // v_front = 0, v_rear = 30, rho = 0: 0 + 0 + 900/4 - 0 = 225
  ASSERT_NEAR(*rss_safe_distance(0.0, 30.0, 0.0, p), 225.0, kTolerance);
  // Clipped: v_front = 20, v_rear = 10, rho = 0.1: 1 + 0.01 + 10.2^2/4 - 33.3333 = 1.01 + 26.01 - 33.3333 -> 0
  EXPECT_EQ(*rss_safe_distance(20.0, 10.0, 0.1, p), 0.0);
}

TEST(RssSafeDistance, SweepAgainstClosedForm) {
  const Params p;
  for (const double rho : {0.0, 0.1, 1.0}) {
    for (const double v_front : speed_grid()) {
      for (const double v_rear : speed_grid()) {
        ASSERT_NEAR(*rss_safe_distance(v_front, v_rear, rho, p), rss(v_front, v_rear, rho), kTolerance)
            << "v_front = " << v_front << ", v_rear = " << v_rear << ", rho = " << rho;
      }
    }
  }
}

TEST(RssFront, HandValuesAndSweep) {
  const Params p;
  // The ego (rear, rho = 0.1) behind a leader, v = 20,20: 70.6867 (see RssSafeDistance.HandValues)
  ASSERT_NEAR(*rss_front(20.0, 20.0, p), 104.02 - 100.0 / 3.0, kTolerance);
  // v_ego = 10, v_leader = 20: clipped to 0
  EXPECT_EQ(*rss_front(10.0, 20.0, p), 0.0);
  for (const double v_ego : speed_grid()) {
    for (const double v_l : speed_grid()) {
      ASSERT_NEAR(*rss_front(v_ego, v_l, p), rss(v_l, v_ego, kRho), kTolerance)
          << "v_ego = " << v_ego << ", v_leader = " << v_l;
    }
  }
}

TEST(RssFront, IsNeverShorterThanTheForbiddenAreaOfALeader) {
  // Checked true before asserting: with the same leader term, RSS adds a_accel rho^2/2 and uses
  // (v + a_accel rho)^2 / (2 a_min,brake) >= v^2 / (2 a_brake(v)) since a_min,brake <= a_brake(v). So the RSS
  // distance is at least Eq 4/5 for every speed pair, not only at equal speeds.
  const Params p;
  for (const double v_ego : speed_grid()) {
    ASSERT_GE(*rss_front(v_ego, v_ego, p), *forbidden_l2(v_ego, v_ego, p)) << "equal speeds " << v_ego;
    for (const double v_l : speed_grid()) {
      ASSERT_GE(*rss_front(v_ego, v_l, p), *forbidden_l2(v_ego, v_l, p)) << "v_ego = " << v_ego << ", v_l = " << v_l;
    }
  }
}

TEST(RssRear, EqualsEq7ExactlyForAllSpeeds) {
  // By design (areas.hpp): f2 gets rho_human in the RSS rear distance, which makes it Eq 7 term by term.
  const Params p;
  for (const double v_ego : speed_grid()) {
    for (const double v_f2 : speed_grid()) {
      ASSERT_EQ(*rss_rear(v_ego, v_f2, p), *negotiable_boundary_f2(v_ego, v_f2, p))
          << "v_ego = " << v_ego << ", v_f2 = " << v_f2;
    }
  }
  // And at 20,20 the hand value of Eq 7: 108.6667
  ASSERT_NEAR(*rss_rear(20.0, 20.0, p), 142.0 - 100.0 / 3.0, kTolerance);
}

// --- Eq 10: elude_time --------------------------------------------------------------------------------------------

TEST(EludeTime, HandValues) {
  const Params p;
  // v_ego = v_f2 = 20, t_merging = 2, a = 2: room = 0*2 + F(f2,ego) = 29.5238; sqrt(29.5238/2) - 0.1
  //   = sqrt(14.7619) - 0.1 = 3.8421 - 0.1 = 3.7421
  ASSERT_NEAR(*elude_time(20.0, 20.0, 2.0, 2.0, p), 3.7421, kHandTolerance);
  ASSERT_NEAR(*elude_time(20.0, 20.0, 2.0, 2.0, p), std::sqrt((20.0 + 300.0 / 7.0 - 100.0 / 3.0) / 2.0) - 0.1,
              kTolerance);
  // v_ego = 25, v_f2 = 15, t = 1, a = 1: F(f2,ego) = [15 + 28.125 - 52.0833]^+ = 0; room = 10*1 + 0 = 10;
  //   sqrt(10) - 0.1 = 3.1623 - 0.1 = 3.0623
  ASSERT_NEAR(*elude_time(25.0, 15.0, 1.0, 1.0, p), std::sqrt(10.0) - 0.1, kTolerance);
  // v_ego = 10, v_f2 = 20, t = 4, a = 2: F = 54.5238; room = -10*4 + 54.5238 = 14.5238; sqrt(7.2619) - 0.1
  //   = 2.6948 - 0.1 = 2.5948
  ASSERT_NEAR(*elude_time(10.0, 20.0, 4.0, 2.0, p), std::sqrt((-40.0 + 20.0 + 300.0 / 7.0 - 100.0 / 12.0) / 2.0) - 0.1,
              kTolerance);
  // t_merging = 0: room = F(f2,ego). v = 15,15, a = 2: sqrt(24.375/2) - 0.1 = 3.4911 - 0.1 = 3.3911
  ASSERT_NEAR(*elude_time(15.0, 15.0, 0.0, 2.0, p), std::sqrt(24.375 / 2.0) - 0.1, kTolerance);
}

TEST(EludeTime, ZeroWhenThereIsNoRoom) {
  const Params p;
  // v_ego = 10, v_f2 = 20, t = 10: room = -10*10 + 54.5238 = -45.4762 <= 0 -> 0
  EXPECT_EQ(*elude_time(10.0, 20.0, 10.0, 2.0, p), 0.0);
  // room exactly 0: v_ego = 30, v_f2 = 0 gives F = 0, t = 0: room = 0 -> 0
  EXPECT_EQ(*elude_time(30.0, 0.0, 0.0, 2.0, p), 0.0);
  // sqrt below rho: v_ego = 30, v_f2 = 0, t = 0.001, a = 1: room = 0.03; sqrt(0.03) - 0.1 = 0.1732 - 0.1 = 0.0732
  ASSERT_NEAR(*elude_time(30.0, 0.0, 0.001, 1.0, p), std::sqrt(0.03) - 0.1, kTolerance);
  // t = 0.0001: room = 0.003; sqrt(0.003) - 0.1 = 0.0548 - 0.1 < 0 -> 0
  EXPECT_EQ(*elude_time(30.0, 0.0, 0.0001, 1.0, p), 0.0);
}

TEST(EludeTime, SweepAgainstClosedForm) {
  const Params p;
  for (const double v_ego : speed_grid()) {
    for (const double v_f2 : speed_grid()) {
      for (const double t : {0.0, 1.0, 4.0}) {
        for (const double a : {0.5, 2.0}) {
          const auto e = elude_time(v_ego, v_f2, t, a, p);
          ASSERT_TRUE(e.has_value());
          ASSERT_NEAR(*e, eq10(v_ego, v_f2, t, a), kTolerance)
              << "v_ego = " << v_ego << ", v_f2 = " << v_f2 << ", t = " << t << ", a = " << a;
          ASSERT_GE(*e, 0.0);
        }
      }
    }
  }
}

TEST(EludeTime, RejectsANonPositiveAcceleration) {
  const Params p;
  for (const double a : {0.0, -0.0, -1.0, -kInf, kInf, kNaN, -std::numeric_limits<double>::denorm_min()}) {
    EXPECT_FALSE(elude_time(20.0, 20.0, 2.0, a, p).has_value()) << "a = " << a;
  }
  // The smallest positive acceleration is valid.
  EXPECT_TRUE(elude_time(20.0, 20.0, 2.0, std::numeric_limits<double>::denorm_min(), p).has_value());
}

TEST(EludeTime, RejectsABadMergingTime) {
  const Params p;
  for (const double t : {-1.0, -std::numeric_limits<double>::denorm_min(), kNaN, kInf, -kInf}) {
    EXPECT_FALSE(elude_time(20.0, 20.0, t, 2.0, p).has_value()) << "t = " << t;
  }
}

// --- Invalid input: every function ----------------------------------------------------------------------------------

/// Every function of areas.hpp that takes two speeds, with the second-speed argument order made uniform.
struct TwoSpeedFunction {
  const char* name;
  std::function<std::optional<double>(double, double, const Params&)> f;
};

std::vector<TwoSpeedFunction> two_speed_functions() {
  return {
      {"forbidden_area(rho)", [](double a, double b, const Params& p) { return forbidden_area(a, b, 0.1, p); }},
      {"forbidden_l1", [](double a, double b, const Params& p) { return forbidden_l1(a, b, p); }},
      {"forbidden_l2", [](double a, double b, const Params& p) { return forbidden_l2(a, b, p); }},
      {"forbidden_f2", [](double a, double b, const Params& p) { return forbidden_f2(a, b, p); }},
      {"negotiable_boundary_f2", [](double a, double b, const Params& p) { return negotiable_boundary_f2(a, b, p); }},
      {"negotiable_area_f2", [](double a, double b, const Params& p) { return negotiable_area_f2(a, b, p); }},
      {"rss_safe_distance(rho)", [](double a, double b, const Params& p) { return rss_safe_distance(a, b, 0.1, p); }},
      {"rss_front", [](double a, double b, const Params& p) { return rss_front(a, b, p); }},
      {"rss_rear", [](double a, double b, const Params& p) { return rss_rear(a, b, p); }},
      {"elude_time", [](double a, double b, const Params& p) { return elude_time(a, b, 1.0, 2.0, p); }},
  };
}

std::vector<double> bad_speeds() {
  return {-1.0,
          -std::numeric_limits<double>::denorm_min(),  // just below 0
          kNaN,
          -kNaN,
          kInf,
          -kInf,
          std::nextafter(30.0, 31.0),  // just above v_max
          31.0,
          1e300};
}

TEST(AreasInvalidInput, EveryFunctionRejectsABadFirstOrSecondSpeed) {
  const Params p;
  for (const auto& fn : two_speed_functions()) {
    for (const double bad : bad_speeds()) {
      EXPECT_FALSE(fn.f(bad, 20.0, p).has_value()) << fn.name << "(" << bad << ", 20)";
      EXPECT_FALSE(fn.f(20.0, bad, p).has_value()) << fn.name << "(20, " << bad << ")";
      EXPECT_FALSE(fn.f(bad, bad, p).has_value()) << fn.name << "(" << bad << ", " << bad << ")";
    }
  }
}

TEST(AreasInvalidInput, EveryFunctionAcceptsTheRangeEndsExactly) {
  const Params p;
  for (const auto& fn : two_speed_functions()) {
    for (const double a : {0.0, -0.0, 30.0}) {
      for (const double b : {0.0, -0.0, 30.0}) {
        EXPECT_TRUE(fn.f(a, b, p).has_value()) << fn.name << "(" << a << ", " << b << ")";
      }
    }
  }
}

TEST(AreasInvalidInput, BrakingDecelerationRejectsABadSpeed) {
  const Params p;
  for (const double bad : bad_speeds()) EXPECT_FALSE(braking_deceleration(bad, p).has_value()) << "v = " << bad;
}

TEST(AreasInvalidInput, SpeedInRangeBoundariesAreExact) {
  const Params p;
  EXPECT_TRUE(speed_in_range(0.0, p));
  EXPECT_TRUE(speed_in_range(-0.0, p));
  EXPECT_TRUE(speed_in_range(30.0, p));
  EXPECT_FALSE(speed_in_range(std::nextafter(30.0, 31.0), p));
  EXPECT_FALSE(speed_in_range(-std::numeric_limits<double>::denorm_min(), p));
  EXPECT_FALSE(speed_in_range(kNaN, p));
  EXPECT_FALSE(speed_in_range(kInf, p));
}

TEST(AreasInvalidInput, SpeedLimitFollowsTheParams) {
  Params p;
  p.v_max_mps = 40.0;
  EXPECT_TRUE(forbidden_l2(35.0, 40.0, p).has_value());
  EXPECT_FALSE(forbidden_l2(35.0, std::nextafter(40.0, 41.0), p).has_value());
}

TEST(AreasInvalidInput, ReactionTimeMustBeFiniteAndNonNegative) {
  const Params p;
  for (const double rho : {-0.1, -std::numeric_limits<double>::denorm_min(), kNaN, kInf, -kInf}) {
    EXPECT_FALSE(forbidden_area(20.0, 20.0, rho, p).has_value()) << "rho = " << rho;
    EXPECT_FALSE(rss_safe_distance(20.0, 20.0, rho, p).has_value()) << "rho = " << rho;
  }
  EXPECT_TRUE(forbidden_area(20.0, 20.0, 0.0, p).has_value());
  EXPECT_TRUE(rss_safe_distance(20.0, 20.0, 0.0, p).has_value());
}

}  // namespace
}  // namespace row
