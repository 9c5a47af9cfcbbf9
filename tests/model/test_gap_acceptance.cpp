/// @file
/// @brief Gap acceptance: Eq 2 (direct merging), Eq 3 (negotiated merging), the RSS rule and classify_gap, as named
/// table-driven cases around each boundary.
///
/// The base scene, every speed 20 m/s, default parameters:
///
/// @verbatim
///   L2   [f2] <-- d(ego,f2) --> . . . . . . . . <-- 100 m --> [l2]
///   L1                            [ego] <------ 100 m ------> [l1]
/// @endverbatim
///
/// Hand values at 20,20 (test_areas.cpp has the arithmetic):
///   F(l1,ego) = F(l2,ego) = 2 + 42.8571 - 33.3333 = 11.5238           (Eq 4, Eq 5)
///   F(f2,ego)             = 20 + 42.8571 - 33.3333 = 29.5238          (Eq 6)
///   F+N(f2,ego)           = 20 + 1 + 121 - 33.3333 = 108.6667         (Eq 7)
///   RSS front             = 2 + 0.01 + 102.01 - 33.3333 = 70.6867
///   RSS rear              = Eq 7 = 108.6667
/// The exact boundaries come from the area functions themselves, so "exactly at F" means the same double the rules
/// compare against; one ulp below is "just below".

#include "row/model/gap_acceptance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "row/model/areas.hpp"

namespace row {
namespace {

constexpr double kTolerance = 1e-4;  ///< For the 4-decimal hand values above.
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const Params kParams{};

double below(double x) { return std::nextafter(x, -kInf); }
double above(double x) { return std::nextafter(x, kInf); }

// The boundaries of the base scene.
double f_leader() { return *forbidden_l2(20.0, 20.0, kParams); }
double f_f2() { return *forbidden_f2(20.0, 20.0, kParams); }
double fn_f2() { return *negotiable_boundary_f2(20.0, 20.0, kParams); }
double rss_front_20() { return *rss_front(20.0, 20.0, kParams); }

TEST(GapBoundaries, AreTheHandValues) {
  ASSERT_NEAR(f_leader(), 11.5238, kTolerance);
  ASSERT_NEAR(f_f2(), 29.5238, kTolerance);
  ASSERT_NEAR(fn_f2(), 108.6667, kTolerance);
  ASSERT_NEAR(rss_front_20(), 70.6867, kTolerance);
  ASSERT_NEAR(*rss_rear(20.0, 20.0, kParams), 108.6667, kTolerance);
}

GapScene base_scene(double d_f2) {
  GapScene s;
  s.v_ego_mps = 20.0;
  s.l1 = GapNeighbour{100.0, 20.0, 0.0};
  s.l2 = GapNeighbour{100.0, 20.0, 0.0};
  s.f2 = GapNeighbour{d_f2, 20.0, 0.0};
  return s;
}

// --- Table: Eq 2, Eq 3 and classify_gap ------------------------------------------------------------------------------

struct GapCase {
  std::string name;
  GapScene scene;
  std::string direct;      ///< direct_merging_gap(...).describe()
  std::string negotiated;  ///< negotiated_merging_gap(...).describe()
  GapKind kind;
  Params params = Params{};
};

GapCase with_f2_gap(std::string name, double d, std::string direct, std::string negotiated, GapKind kind) {
  return GapCase{std::move(name), base_scene(d), std::move(direct), std::move(negotiated), kind};
}

GapCase changed(std::string name, void (*change)(GapScene&), std::string direct, std::string negotiated, GapKind kind) {
  GapScene s = base_scene(60.0);  // inside f2's negotiable area: 29.5238 <= 60 <= 108.6667
  change(s);
  return GapCase{std::move(name), s, std::move(direct), std::move(negotiated), kind};
}

std::vector<GapCase> gap_cases() {
  std::vector<GapCase> cases = {
      // Row 3 of Eq 2 and Eq 3, d(ego, f2) around F and F+N.
      with_f2_gap("f2_overlapping", -1.0, "f2_negotiable", "f2_forbidden", GapKind::none),
      with_f2_gap("f2_zero_gap", 0.0, "f2_negotiable", "f2_forbidden", GapKind::none),
      with_f2_gap("f2_just_below_F", below(f_f2()), "f2_negotiable", "f2_forbidden", GapKind::none),
      with_f2_gap("f2_exactly_F", f_f2(), "f2_negotiable", "accepted", GapKind::negotiated),
      with_f2_gap("f2_just_above_F", above(f_f2()), "f2_negotiable", "accepted", GapKind::negotiated),
      with_f2_gap("f2_inside_negotiable", 60.0, "f2_negotiable", "accepted", GapKind::negotiated),
      with_f2_gap("f2_just_below_F_plus_N", below(fn_f2()), "f2_negotiable", "accepted", GapKind::negotiated),
      // At F+N exactly both rules hold (Eq 2: d >= F+N; Eq 3: d <= F+N); classify prefers direct.
      with_f2_gap("f2_exactly_F_plus_N", fn_f2(), "accepted", "accepted", GapKind::direct),
      with_f2_gap("f2_just_above_F_plus_N", above(fn_f2()), "accepted", "f2_beyond_negotiable", GapKind::direct),
      with_f2_gap("f2_far", 500.0, "accepted", "f2_beyond_negotiable", GapKind::direct),

      // Rows 1 and 2: the leaders' forbidden areas.
      changed(
          "l1_exactly_F", [](GapScene& s) { s.l1->gap_m = f_leader(); }, "f2_negotiable", "accepted",
          GapKind::negotiated),
      changed(
          "l1_just_below_F", [](GapScene& s) { s.l1->gap_m = below(f_leader()); }, "l1_forbidden,f2_negotiable",
          "l1_forbidden", GapKind::none),
      changed(
          "l2_exactly_F", [](GapScene& s) { s.l2->gap_m = f_leader(); }, "f2_negotiable", "accepted",
          GapKind::negotiated),
      changed(
          "l2_just_below_F", [](GapScene& s) { s.l2->gap_m = below(f_leader()); }, "l2_forbidden,f2_negotiable",
          "l2_forbidden", GapKind::none),
      // A much faster leader owns no forbidden area ([.]^+ = 0): a touching gap of 0 m is still allowed.
      changed(
          "l2_much_faster_zero_gap",
          [](GapScene& s) {
            s.l2->speed_mps = 30.0;  // F(l2,ego) at 20,30 = [2 + 42.8571 - 75]^+ = 0
            s.l2->gap_m = 0.0;
          },
          "f2_negotiable", "accepted", GapKind::negotiated),
      changed(
          "l2_much_faster_overlap",
          [](GapScene& s) {
            s.l2->speed_mps = 30.0;
            s.l2->gap_m = -0.5;
          },
          "l2_forbidden,f2_negotiable", "l2_forbidden", GapKind::none),

      // Row 4: accelerations, tolerance 0 (the paper's a_f2 <= 0, a_l1 >= 0, a_l2 >= 0).
      changed(
          "f2_accel_zero", [](GapScene& s) { s.f2->accel_mps2 = 0.0; }, "f2_negotiable", "accepted",
          GapKind::negotiated),
      changed(
          "f2_braking", [](GapScene& s) { s.f2->accel_mps2 = -3.0; }, "f2_negotiable", "accepted", GapKind::negotiated),
      changed(
          "f2_accel_smallest_positive",
          [](GapScene& s) { s.f2->accel_mps2 = std::numeric_limits<double>::denorm_min(); },
          "f2_negotiable,f2_accelerating", "f2_accelerating", GapKind::none),
      changed(
          "f2_accelerating", [](GapScene& s) { s.f2->accel_mps2 = 0.5; }, "f2_negotiable,f2_accelerating",
          "f2_accelerating", GapKind::none),
      changed(
          "l1_accel_zero", [](GapScene& s) { s.l1->accel_mps2 = 0.0; }, "f2_negotiable", "accepted",
          GapKind::negotiated),
      changed(
          "l1_accelerating", [](GapScene& s) { s.l1->accel_mps2 = 1.0; }, "f2_negotiable", "accepted",
          GapKind::negotiated),
      changed(
          "l1_braking_smallest", [](GapScene& s) { s.l1->accel_mps2 = -std::numeric_limits<double>::denorm_min(); },
          "f2_negotiable,l1_braking", "l1_braking", GapKind::none),
      changed(
          "l1_braking", [](GapScene& s) { s.l1->accel_mps2 = -0.5; }, "f2_negotiable,l1_braking", "l1_braking",
          GapKind::none),
      changed(
          "l2_braking", [](GapScene& s) { s.l2->accel_mps2 = -0.5; }, "f2_negotiable,l2_braking", "l2_braking",
          GapKind::none),
      // A direct gap with a braking leader is not direct any more, and not negotiated either.
      GapCase{"direct_gap_but_l2_braking",
              [] {
                GapScene s = base_scene(500.0);
                s.l2->accel_mps2 = -1.0;
                return s;
              }(),
              "l2_braking", "f2_beyond_negotiable,l2_braking", GapKind::none},
      // Every condition that can fail together, reported in enum order.
      GapCase{"everything_wrong",
              [] {
                GapScene s = base_scene(0.0);
                s.l1 = GapNeighbour{0.0, 0.0, -1.0};  // F(l1,ego) at 20,0 = 2 + 42.8571 = 44.8571 > 0
                s.l2 = GapNeighbour{0.0, 0.0, -1.0};
                s.f2->accel_mps2 = 1.0;
                return s;
              }(),
              "l1_forbidden,l2_forbidden,f2_negotiable,f2_accelerating,l1_braking,l2_braking",
              "l1_forbidden,l2_forbidden,f2_forbidden,f2_accelerating,l1_braking,l2_braking", GapKind::none},

      // Absent neighbours satisfy their conditions; without f2 there is nobody to negotiate with.
      changed(
          "no_l1", [](GapScene& s) { s.l1.reset(); }, "f2_negotiable", "accepted", GapKind::negotiated),
      changed(
          "no_l2", [](GapScene& s) { s.l2.reset(); }, "f2_negotiable", "accepted", GapKind::negotiated),
      changed(
          "no_f2", [](GapScene& s) { s.f2.reset(); }, "accepted", "f2_beyond_negotiable", GapKind::direct),
      GapCase{"empty_road", GapScene{20.0, std::nullopt, std::nullopt, std::nullopt}, "accepted",
              "f2_beyond_negotiable", GapKind::direct},
      changed(
          "no_f2_l1_too_close",
          [](GapScene& s) {
            s.f2.reset();
            s.l1->gap_m = 5.0;
          },
          "l1_forbidden", "l1_forbidden,f2_beyond_negotiable", GapKind::none),

      // Speeds: the ends of [0, v_max] are valid, anything outside is invalid_speed and nothing else.
      changed(
          "ego_at_rest", [](GapScene& s) { s.v_ego_mps = 0.0; },
          // F(f2,ego) at 0,20 = 20 + 42.8571 - 0 = 62.8571 > 60: inside the forbidden area
          "f2_negotiable", "f2_forbidden", GapKind::none),
      changed(
          "ego_at_v_max", [](GapScene& s) { s.v_ego_mps = 30.0; },
          // F(f2,ego) at 30,20 = [20 + 42.8571 - 75]^+ = 0; F+N = [142 - 75]^+ = 67 > 60; F(l,ego) at 30,20 =
          // 3 + 75 - 33.3333 = 44.6667 < 100
          "f2_negotiable", "accepted", GapKind::negotiated),
      changed(
          "ego_negative", [](GapScene& s) { s.v_ego_mps = -1.0; }, "invalid_speed", "invalid_speed", GapKind::none),
      changed(
          "ego_nan", [](GapScene& s) { s.v_ego_mps = kNaN; }, "invalid_speed", "invalid_speed", GapKind::none),
      changed(
          "ego_inf", [](GapScene& s) { s.v_ego_mps = kInf; }, "invalid_speed", "invalid_speed", GapKind::none),
      changed(
          "ego_above_v_max", [](GapScene& s) { s.v_ego_mps = above(30.0); }, "invalid_speed", "invalid_speed",
          GapKind::none),
      changed(
          "l1_nan", [](GapScene& s) { s.l1->speed_mps = kNaN; }, "invalid_speed", "invalid_speed", GapKind::none),
      changed(
          "l2_inf", [](GapScene& s) { s.l2->speed_mps = kInf; }, "invalid_speed", "invalid_speed", GapKind::none),
      changed(
          "f2_above_v_max", [](GapScene& s) { s.f2->speed_mps = 31.0; }, "invalid_speed", "invalid_speed",
          GapKind::none),
      changed(
          "f2_negative", [](GapScene& s) { s.f2->speed_mps = -0.5; }, "invalid_speed", "invalid_speed", GapKind::none),
  };

  // With a tolerance the boundaries move to +-tolerance, still with "strictly beyond fails".
  Params tolerant;
  tolerant.accel_tolerance_mps2 = 0.2;
  auto tolerant_case = [&](std::string name, void (*change)(GapScene&), std::string direct, std::string negotiated,
                           GapKind kind) {
    GapCase c = changed(std::move(name), change, std::move(direct), std::move(negotiated), kind);
    c.params = tolerant;
    return c;
  };
  cases.push_back(tolerant_case(
      "tol_f2_accel_at_tolerance", [](GapScene& s) { s.f2->accel_mps2 = 0.2; }, "f2_negotiable", "accepted",
      GapKind::negotiated));
  cases.push_back(tolerant_case(
      "tol_f2_accel_above_tolerance", [](GapScene& s) { s.f2->accel_mps2 = above(0.2); },
      "f2_negotiable,f2_accelerating", "f2_accelerating", GapKind::none));
  cases.push_back(tolerant_case(
      "tol_l1_brake_at_tolerance", [](GapScene& s) { s.l1->accel_mps2 = -0.2; }, "f2_negotiable", "accepted",
      GapKind::negotiated));
  cases.push_back(tolerant_case(
      "tol_l1_brake_beyond_tolerance", [](GapScene& s) { s.l1->accel_mps2 = below(-0.2); }, "f2_negotiable,l1_braking",
      "l1_braking", GapKind::none));
  cases.push_back(tolerant_case(
      "tol_l2_brake_beyond_tolerance", [](GapScene& s) { s.l2->accel_mps2 = -0.3; }, "f2_negotiable,l2_braking",
      "l2_braking", GapKind::none));
  return cases;
}

class GapAcceptance : public ::testing::TestWithParam<GapCase> {};

TEST_P(GapAcceptance, Eq2DirectMerging) {
  const GapCase& c = GetParam();
  const GapVerdict v = direct_merging_gap(c.scene, c.params);
  EXPECT_EQ(v.describe(), c.direct);
  EXPECT_EQ(v.accepted(), c.direct == "accepted");
}

TEST_P(GapAcceptance, Eq3NegotiatedMerging) {
  const GapCase& c = GetParam();
  const GapVerdict v = negotiated_merging_gap(c.scene, c.params);
  EXPECT_EQ(v.describe(), c.negotiated);
  EXPECT_EQ(v.accepted(), c.negotiated == "accepted");
}

TEST_P(GapAcceptance, ClassifyGap) {
  const GapCase& c = GetParam();
  EXPECT_EQ(classify_gap(c.scene, c.params), c.kind) << "got " << to_string(classify_gap(c.scene, c.params));
}

INSTANTIATE_TEST_SUITE_P(Cases, GapAcceptance, ::testing::ValuesIn(gap_cases()),
                         [](const ::testing::TestParamInfo<GapCase>& case_info) { return case_info.param.name; });

// --- Table: the RSS rule
// -----------------------------------------------------------------------------------------------

struct RssCase {
  std::string name;
  GapScene scene;
  std::string verdict;  ///< rss_gap(...).describe()
};

RssCase rss_case(std::string name, void (*change)(GapScene&), std::string verdict) {
  GapScene s = base_scene(200.0);  // > RSS rear 108.6667
  change(s);
  return RssCase{std::move(name), s, std::move(verdict)};
}

std::vector<RssCase> rss_cases() {
  return {
      rss_case(
          "base", [](GapScene&) {}, "accepted"),
      rss_case(
          "f2_exactly_rss_rear", [](GapScene& s) { s.f2->gap_m = *rss_rear(20.0, 20.0, kParams); }, "accepted"),
      rss_case(
          "f2_just_below_rss_rear", [](GapScene& s) { s.f2->gap_m = below(*rss_rear(20.0, 20.0, kParams)); },
          "rss_rear_f2"),
      rss_case(
          "l1_exactly_rss_front", [](GapScene& s) { s.l1->gap_m = rss_front_20(); }, "accepted"),
      rss_case(
          "l1_just_below_rss_front", [](GapScene& s) { s.l1->gap_m = below(rss_front_20()); }, "rss_front_l1"),
      rss_case(
          "l2_exactly_rss_front", [](GapScene& s) { s.l2->gap_m = rss_front_20(); }, "accepted"),
      rss_case(
          "l2_just_below_rss_front", [](GapScene& s) { s.l2->gap_m = below(rss_front_20()); }, "rss_front_l2"),
      // RSS is stricter than Eq 5 towards a leader: at d = F(l2,ego) = 11.5238 < 70.6867 it refuses.
      rss_case(
          "l2_at_forbidden_area", [](GapScene& s) { s.l2->gap_m = f_leader(); }, "rss_front_l2"),
      // RSS has no acceleration conditions.
      rss_case(
          "accelerations_ignored",
          [](GapScene& s) {
            s.f2->accel_mps2 = 2.0;
            s.l1->accel_mps2 = -6.0;
            s.l2->accel_mps2 = -6.0;
          },
          "accepted"),
      rss_case(
          "all_too_close",
          [](GapScene& s) {
            s.l1->gap_m = 10.0;
            s.l2->gap_m = 10.0;
            s.f2->gap_m = 10.0;
          },
          "rss_front_l1,rss_front_l2,rss_rear_f2"),
      rss_case(
          "no_neighbours",
          [](GapScene& s) {
            s.l1.reset();
            s.l2.reset();
            s.f2.reset();
          },
          "accepted"),
      rss_case(
          "ego_nan", [](GapScene& s) { s.v_ego_mps = kNaN; }, "invalid_speed"),
      rss_case(
          "f2_above_v_max", [](GapScene& s) { s.f2->speed_mps = 30.5; }, "invalid_speed"),
      rss_case(
          "l1_negative", [](GapScene& s) { s.l1->speed_mps = -1.0; }, "invalid_speed"),
  };
}

class RssGap : public ::testing::TestWithParam<RssCase> {};

TEST_P(RssGap, Verdict) {
  const RssCase& c = GetParam();
  const GapVerdict v = rss_gap(c.scene, kParams);
  EXPECT_EQ(v.describe(), c.verdict);
  EXPECT_EQ(v.accepted(), c.verdict == "accepted");
}

INSTANTIATE_TEST_SUITE_P(Cases, RssGap, ::testing::ValuesIn(rss_cases()),
                         [](const ::testing::TestParamInfo<RssCase>& case_info) { return case_info.param.name; });

// --- The rules over a speed sweep ------------------------------------------------------------------------------------

TEST(GapAcceptanceSweep, BoundariesMatchTheAreasAtEverySpeed) {
  // For every (v_ego, v_f2) on the 0..30 grid: d = F is negotiated, one ulp below is refused, d = F+N is direct.
  for (int i = 0; i <= 60; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const double v_ego = 0.5 * i;
      const double v_f2 = 0.5 * j;
      const double f = *forbidden_f2(v_ego, v_f2, kParams);
      const double fn = *negotiable_boundary_f2(v_ego, v_f2, kParams);
      GapScene s{v_ego, std::nullopt, std::nullopt, GapNeighbour{f, v_f2, 0.0}};
      ASSERT_TRUE(negotiated_merging_gap(s, kParams).accepted()) << "v_ego = " << v_ego << ", v_f2 = " << v_f2;
      s.f2->gap_m = below(f);
      ASSERT_TRUE(negotiated_merging_gap(s, kParams).failed(GapCondition::f2_forbidden));
      s.f2->gap_m = fn;
      ASSERT_TRUE(direct_merging_gap(s, kParams).accepted());
      ASSERT_EQ(classify_gap(s, kParams), GapKind::direct);
      // RSS rear is Eq 7: the RSS rule and Eq 2 agree on f2 at every speed.
      ASSERT_TRUE(rss_gap(s, kParams).accepted());
      s.f2->gap_m = below(fn);
      ASSERT_TRUE(direct_merging_gap(s, kParams).failed(GapCondition::f2_negotiable));
      ASSERT_TRUE(rss_gap(s, kParams).failed(GapCondition::rss_rear_f2));
    }
  }
}

// --- Input the rules cannot judge ----------------------------------------------------------------------------------

// A comparison with NaN is false, so an unchecked NaN would pass every row: the rules refuse it as invalid input.
TEST(GapAcceptanceInvalid, NaNGapIsRefused) {
  GapScene s = base_scene(kNaN);
  for (const GapVerdict& v :
       {direct_merging_gap(s, kParams), negotiated_merging_gap(s, kParams), rss_gap(s, kParams)}) {
    EXPECT_EQ(v.describe(), "invalid_speed");
  }
  EXPECT_EQ(classify_gap(s, kParams), GapKind::none);
  s = base_scene(60.0);
  s.l1->gap_m = kNaN;
  EXPECT_FALSE(negotiated_merging_gap(s, kParams).accepted());
}

TEST(GapAcceptanceInvalid, NaNAccelerationIsRefused) {
  GapScene s = base_scene(500.0);
  s.f2->accel_mps2 = kNaN;
  EXPECT_EQ(direct_merging_gap(s, kParams).describe(), "invalid_speed");
  EXPECT_EQ(classify_gap(s, kParams), GapKind::none);
}

TEST(GapAcceptanceInvalid, InvalidSpeedIsTheOnlyConditionReported) {
  GapScene s = base_scene(0.0);  // also inside f2's forbidden area
  s.v_ego_mps = -5.0;
  for (const GapVerdict& v :
       {direct_merging_gap(s, kParams), negotiated_merging_gap(s, kParams), rss_gap(s, kParams)}) {
    EXPECT_TRUE(v.failed(GapCondition::invalid_speed));
    EXPECT_FALSE(v.failed(GapCondition::f2_forbidden));
    EXPECT_FALSE(v.failed(GapCondition::f2_negotiable));
    EXPECT_EQ(v.describe(), "invalid_speed");
  }
}

// --- GapVerdict, to_string
// ---------------------------------------------------------------------------------------------

TEST(GapVerdict, EmptyIsAccepted) {
  const GapVerdict v;
  EXPECT_TRUE(v.accepted());
  EXPECT_EQ(v.describe(), "accepted");
  for (std::size_t i = 0; i < gap_condition_count; ++i) EXPECT_FALSE(v.failed(static_cast<GapCondition>(i)));
}

TEST(GapVerdict, DescribeListsInEnumOrderRegardlessOfFailOrder) {
  GapVerdict v;
  v.fail(GapCondition::l2_braking);
  v.fail(GapCondition::l1_forbidden);
  v.fail(GapCondition::l2_braking);  // twice: listed once
  EXPECT_FALSE(v.accepted());
  EXPECT_TRUE(v.failed(GapCondition::l1_forbidden));
  EXPECT_TRUE(v.failed(GapCondition::l2_braking));
  EXPECT_FALSE(v.failed(GapCondition::l1_braking));
  EXPECT_EQ(v.describe(), "l1_forbidden,l2_braking");
}

TEST(GapVerdict, DescribeWithEveryCondition) {
  GapVerdict v;
  for (std::size_t i = gap_condition_count; i-- > 0;) v.fail(static_cast<GapCondition>(i));
  EXPECT_EQ(v.describe(),
            "invalid_speed,l1_forbidden,l2_forbidden,f2_negotiable,f2_forbidden,f2_beyond_negotiable,"
            "f2_accelerating,l1_braking,l2_braking,rss_front_l1,rss_front_l2,rss_rear_f2");
}

TEST(GapVerdict, SingleConditions) {
  for (std::size_t i = 0; i < gap_condition_count; ++i) {
    const auto c = static_cast<GapCondition>(i);
    GapVerdict v;
    v.fail(c);
    EXPECT_EQ(v.describe(), to_string(c));
  }
}

TEST(GapToString, ConditionNames) {
  EXPECT_STREQ(to_string(GapCondition::invalid_speed), "invalid_speed");
  EXPECT_STREQ(to_string(GapCondition::f2_forbidden), "f2_forbidden");
  EXPECT_STREQ(to_string(GapCondition::rss_rear_f2), "rss_rear_f2");
  EXPECT_STREQ(to_string(static_cast<GapCondition>(gap_condition_count)), "unknown");
  EXPECT_STREQ(to_string(static_cast<GapCondition>(200)), "unknown");
}

TEST(GapToString, KindNames) {
  EXPECT_STREQ(to_string(GapKind::direct), "direct");
  EXPECT_STREQ(to_string(GapKind::negotiated), "negotiated");
  EXPECT_STREQ(to_string(GapKind::none), "none");
  EXPECT_STREQ(to_string(static_cast<GapKind>(7)), "unknown");
}

}  // namespace
}  // namespace row
