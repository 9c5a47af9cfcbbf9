/// @file
/// @brief Params: the defaults are the paper's (Section 5.1), validate() accepts them and names the first bad value.

#include "row/model/params.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace row {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// --- Defaults ----------------------------------------------------------------------------------------------------

TEST(ParamsDefaults, AreThePaperSection51Values) {
  // Section 5.1: l_vehicle = 5 m, a_max,accel = 2, a_min,brake = 2, a_max,brake = 6 m/s^2, rho = 0.1 s,
  // rho_human = 1 s, v_max = 30 m/s. Exact: these are the literal values of the paper.
  const Params p;
  EXPECT_EQ(p.vehicle_length_m, 5.0);
  EXPECT_EQ(p.a_max_accel_mps2, 2.0);
  EXPECT_EQ(p.a_min_brake_mps2, 2.0);
  EXPECT_EQ(p.a_max_brake_mps2, 6.0);
  EXPECT_EQ(p.rho_s, 0.1);
  EXPECT_EQ(p.rho_human_s, 1.0);
  EXPECT_EQ(p.v_max_mps, 30.0);
}

TEST(ParamsDefaults, FeedbackWindowIsThreeSeconds) {
  // Section 3.5.2: "we set the feedback waiting time as 3 s".
  const Params p;
  EXPECT_EQ(p.feedback_window, std::chrono::seconds{3});
  EXPECT_EQ(p.feedback_window.count(), 3'000'000'000);
}

TEST(ParamsDefaults, ProjectChoicesAreTheDocumentedOnes) {
  const Params p;
  EXPECT_EQ(p.lateral_duration_s, 4.0);
  EXPECT_EQ(p.lane_entry_progress, 0.25);
  EXPECT_EQ(p.accel_tolerance_mps2, 0.0);  // 0 reproduces Eq 2-3 exactly (a_f2 <= 0, a_l1 >= 0, a_l2 >= 0)
  EXPECT_EQ(p.state_freshness, std::chrono::milliseconds{500});
  EXPECT_EQ(p.comfort_brake_mps2, 2.0);
  EXPECT_EQ(p.search_horizon_m, 200.0);
  EXPECT_EQ(p.drop_back_speed_delta_mps, 3.0);
}

// --- validate(): accepted sets -----------------------------------------------------------------------------------

TEST(ParamsValidate, AcceptsTheDefaults) {
  const auto message = validate(Params{});
  EXPECT_FALSE(message.has_value()) << *message;
}

struct AcceptedCase {
  const char* name;
  std::function<void(Params&)> change;
};

class ParamsValidateAccepts : public ::testing::TestWithParam<AcceptedCase> {};

TEST_P(ParamsValidateAccepts, Boundary) {
  Params p;
  GetParam().change(p);
  const auto message = validate(p);
  EXPECT_FALSE(message.has_value()) << *message;
}

INSTANTIATE_TEST_SUITE_P(
    Boundaries, ParamsValidateAccepts,
    ::testing::Values(
        // a_min_brake == a_max_brake is allowed (Eq 1-2 then gives a constant braking deceleration).
        AcceptedCase{"a_min_brake_equal_to_a_max_brake", [](Params& p) { p.a_min_brake_mps2 = p.a_max_brake_mps2; }},
        // Reaction times are non-negative times: zero is a valid (idealised) reaction lag.
        AcceptedCase{"rho_zero", [](Params& p) { p.rho_s = 0.0; }},
        AcceptedCase{"rho_human_zero", [](Params& p) { p.rho_human_s = 0.0; }},
        AcceptedCase{"accel_tolerance_zero", [](Params& p) { p.accel_tolerance_mps2 = 0.0; }},
        AcceptedCase{"lane_entry_progress_just_above_0",
                     [](Params& p) { p.lane_entry_progress = std::nextafter(0.0, 1.0); }},
        AcceptedCase{"lane_entry_progress_just_below_1",
                     [](Params& p) { p.lane_entry_progress = std::nextafter(1.0, 0.0); }},
        AcceptedCase{"feedback_window_one_ns", [](Params& p) { p.feedback_window = std::chrono::nanoseconds{1}; }},
        AcceptedCase{"state_freshness_one_ns", [](Params& p) { p.state_freshness = std::chrono::nanoseconds{1}; }},
        AcceptedCase{"comfort_brake_equal_to_a_max_brake",
                     [](Params& p) { p.comfort_brake_mps2 = p.a_max_brake_mps2; }},
        AcceptedCase{"drop_back_zero", [](Params& p) { p.drop_back_speed_delta_mps = 0.0; }},
        AcceptedCase{"drop_back_just_below_v_max",
                     [](Params& p) { p.drop_back_speed_delta_mps = std::nextafter(p.v_max_mps, 0.0); }}),
    [](const ::testing::TestParamInfo<AcceptedCase>& case_info) { return std::string(case_info.param.name); });

// --- validate(): rejected sets -----------------------------------------------------------------------------------

struct RejectedCase {
  const char* name;
  std::function<void(Params&)> change;
  const char* parameter;  ///< The name the message must start with ("parameter <name> = ...").
};

class ParamsValidateRejects : public ::testing::TestWithParam<RejectedCase> {};

TEST_P(ParamsValidateRejects, NamesTheParameter) {
  Params p;
  GetParam().change(p);
  const auto message = validate(p);
  ASSERT_TRUE(message.has_value());
  const std::string expected_prefix = std::string("parameter ") + GetParam().parameter + " = ";
  EXPECT_EQ(message->rfind(expected_prefix, 0), 0U) << "message: " << *message;
}

INSTANTIATE_TEST_SUITE_P(
    BadValues, ParamsValidateRejects,
    ::testing::Values(
        RejectedCase{"a_min_brake_above_a_max_brake", [](Params& p) { p.a_min_brake_mps2 = 7.0; }, "a_min_brake_mps2"},
        RejectedCase{"a_min_brake_just_above_a_max_brake",
                     [](Params& p) { p.a_min_brake_mps2 = std::nextafter(p.a_max_brake_mps2, 10.0); },
                     "a_min_brake_mps2"},
        RejectedCase{"vehicle_length_zero", [](Params& p) { p.vehicle_length_m = 0.0; }, "vehicle_length_m"},
        RejectedCase{"vehicle_length_negative", [](Params& p) { p.vehicle_length_m = -5.0; }, "vehicle_length_m"},
        RejectedCase{"a_max_accel_zero", [](Params& p) { p.a_max_accel_mps2 = 0.0; }, "a_max_accel_mps2"},
        RejectedCase{"a_min_brake_zero", [](Params& p) { p.a_min_brake_mps2 = 0.0; }, "a_min_brake_mps2"},
        RejectedCase{"a_max_brake_negative", [](Params& p) { p.a_max_brake_mps2 = -6.0; }, "a_max_brake_mps2"},
        RejectedCase{"rho_negative", [](Params& p) { p.rho_s = -0.1; }, "rho_s"},
        RejectedCase{"rho_human_negative", [](Params& p) { p.rho_human_s = -1.0; }, "rho_human_s"},
        RejectedCase{"v_max_zero", [](Params& p) { p.v_max_mps = 0.0; }, "v_max_mps"},
        RejectedCase{"feedback_window_zero", [](Params& p) { p.feedback_window = Duration{0}; }, "feedback_window_s"},
        RejectedCase{"feedback_window_negative", [](Params& p) { p.feedback_window = -std::chrono::seconds{3}; },
                     "feedback_window_s"},
        RejectedCase{"lateral_duration_zero", [](Params& p) { p.lateral_duration_s = 0.0; }, "lateral_duration_s"},
        RejectedCase{"lateral_duration_negative", [](Params& p) { p.lateral_duration_s = -4.0; }, "lateral_duration_s"},
        RejectedCase{"lane_entry_progress_zero", [](Params& p) { p.lane_entry_progress = 0.0; }, "lane_entry_progress"},
        RejectedCase{"lane_entry_progress_one", [](Params& p) { p.lane_entry_progress = 1.0; }, "lane_entry_progress"},
        RejectedCase{"lane_entry_progress_negative", [](Params& p) { p.lane_entry_progress = -0.25; },
                     "lane_entry_progress"},
        RejectedCase{"lane_entry_progress_above_one", [](Params& p) { p.lane_entry_progress = 1.25; },
                     "lane_entry_progress"},
        RejectedCase{"accel_tolerance_negative", [](Params& p) { p.accel_tolerance_mps2 = -0.1; },
                     "accel_tolerance_mps2"},
        RejectedCase{"state_freshness_zero", [](Params& p) { p.state_freshness = Duration{0}; }, "state_freshness_s"},
        RejectedCase{"state_freshness_negative", [](Params& p) { p.state_freshness = -std::chrono::milliseconds{1}; },
                     "state_freshness_s"},
        RejectedCase{"comfort_brake_zero", [](Params& p) { p.comfort_brake_mps2 = 0.0; }, "comfort_brake_mps2"},
        RejectedCase{"comfort_brake_above_a_max_brake", [](Params& p) { p.comfort_brake_mps2 = 6.5; },
                     "comfort_brake_mps2"},
        RejectedCase{"search_horizon_zero", [](Params& p) { p.search_horizon_m = 0.0; }, "search_horizon_m"},
        RejectedCase{"drop_back_negative", [](Params& p) { p.drop_back_speed_delta_mps = -1.0; },
                     "drop_back_speed_delta_mps"},
        RejectedCase{"drop_back_equal_to_v_max", [](Params& p) { p.drop_back_speed_delta_mps = p.v_max_mps; },
                     "drop_back_speed_delta_mps"}),
    [](const ::testing::TestParamInfo<RejectedCase>& case_info) { return std::string(case_info.param.name); });

// Every double member, with the name validate() reports for it.
struct DoubleMember {
  double Params::*member;
  const char* name;
};

const std::vector<DoubleMember>& double_members() {
  static const std::vector<DoubleMember> members = {
      {&Params::vehicle_length_m, "vehicle_length_m"},
      {&Params::a_max_accel_mps2, "a_max_accel_mps2"},
      {&Params::a_min_brake_mps2, "a_min_brake_mps2"},
      {&Params::a_max_brake_mps2, "a_max_brake_mps2"},
      {&Params::rho_s, "rho_s"},
      {&Params::rho_human_s, "rho_human_s"},
      {&Params::v_max_mps, "v_max_mps"},
      {&Params::lateral_duration_s, "lateral_duration_s"},
      {&Params::lane_entry_progress, "lane_entry_progress"},
      {&Params::accel_tolerance_mps2, "accel_tolerance_mps2"},
      {&Params::comfort_brake_mps2, "comfort_brake_mps2"},
      {&Params::search_horizon_m, "search_horizon_m"},
      {&Params::drop_back_speed_delta_mps, "drop_back_speed_delta_mps"},
  };
  return members;
}

void expect_rejected_naming(double bad_value, const char* what) {
  for (const auto& m : double_members()) {
    Params p;
    p.*(m.member) = bad_value;
    const auto message = validate(p);
    ASSERT_TRUE(message.has_value()) << m.name << " = " << what << " was accepted";
    const std::string expected_prefix = std::string("parameter ") + m.name + " = ";
    EXPECT_EQ(message->rfind(expected_prefix, 0), 0U) << m.name << " = " << what << ", message: " << *message;
  }
}

TEST(ParamsValidate, RejectsNaNInEveryMember) { expect_rejected_naming(kNaN, "NaN"); }

TEST(ParamsValidate, RejectsPlusInfinityInEveryMember) { expect_rejected_naming(kInf, "+inf"); }

TEST(ParamsValidate, RejectsMinusInfinityInEveryMember) { expect_rejected_naming(-kInf, "-inf"); }

TEST(ParamsValidate, RejectsANegativeValueInEveryMember) { expect_rejected_naming(-1.0, "-1"); }

TEST(ParamsValidate, MessageSaysWhy) {
  Params p;
  p.a_min_brake_mps2 = 7.0;
  const auto message = validate(p);
  ASSERT_TRUE(message.has_value());
  EXPECT_EQ(*message, "parameter a_min_brake_mps2 = 7: must not exceed a_max_brake_mps2");
}

TEST(ParamsValidate, NamesTheFirstBadValueWhenSeveralAreBad) {
  // vehicle_length_m comes first in the declaration order, v_max_mps later: the message names the first.
  Params p;
  p.v_max_mps = -1.0;
  p.vehicle_length_m = kNaN;
  const auto message = validate(p);
  ASSERT_TRUE(message.has_value());
  EXPECT_EQ(message->rfind("parameter vehicle_length_m = ", 0), 0U) << *message;
}

}  // namespace
}  // namespace row
