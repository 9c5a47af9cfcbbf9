// Both lane-change strategies stepped by hand against scenes built in the test (speeds all 20 m/s, so
// F(l2,ego) = 11.524 m, F(f2,ego) = 29.524 m, F+N = 108.667 m, RSS front 70.687 m, RSS rear 108.667 m).
//
//   L2   [f2] <-- gap_f2 --> [ego's place] <-- gap_l2 --> [l2]       traffic ->
//   L1                        [ego] (front bumper at 0)
#include <gtest/gtest.h>

#include "row/model/areas.hpp"
#include "row/vehicle/strategy.hpp"

namespace row {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr double kLength = 5.0;

VehicleState vehicle(const char* id, LaneIndex lane, double position, Time stamp, double accel = 0.0) {
  VehicleState v;
  v.id = id;
  v.lane = lane;
  v.target_lane = lane;
  v.position_m = position;
  v.speed_mps = 20.0;
  v.accel_mps2 = accel;
  v.stamp = stamp;
  return v;
}

class StrategyTest : public ::testing::Test {
 protected:
  // The new strategy's first step only shows the turn signal (FCFS: the intent is heard before any move it
  // claims); make() takes that step 0.1 s before the test's time 0, on an empty road.
  void make(StrategyKind kind) {
    strategy_ = make_strategy(StrategySetup{kind, "ego", 1, 2, params_});
    if (kind == StrategyKind::new_strategy) signal_ = step(milliseconds{-100});
  }
  // A scene with l2 `gap_l2` ahead of the ego's front and f2 `gap_f2` behind its rear.
  void scene(double gap_l2, double gap_f2, Time stamp, double f2_accel = 0.0) {
    perceived_.clear();
    perceived_["l2"] = Perceived{vehicle("l2", 2, gap_l2 + kLength, stamp), false};
    perceived_["f2"] = Perceived{vehicle("f2", 2, -kLength - gap_f2, stamp, f2_accel), false};
  }
  StrategyOutput step(Time now, std::vector<MergeResponse> responses = {}) {
    ego_.stamp = now;
    StrategyInput in;
    in.now = now;
    in.dt_s = 0.1;
    in.ego = &ego_;
    in.perceived = &perceived_;
    in.responses = std::move(responses);
    return strategy_->step(in);
  }
  template <class T>
  static std::vector<T> sent(const StrategyOutput& out) {
    std::vector<T> v;
    for (const auto& m : out.send) {
      if (const auto* x = std::get_if<T>(&m)) v.push_back(*x);
    }
    return v;
  }

  Params params_;
  std::unique_ptr<LaneChangeStrategy> strategy_;
  StrategyOutput signal_;
  VehicleState ego_ = vehicle("ego", 1, 0.0, {});
  Perception perceived_;
};

TEST_F(StrategyTest, NewStrategyMergesDirectlyWhenEq2Holds) {
  make(StrategyKind::new_strategy);
  scene(50.0, 120.0, {});
  const auto out = step({});
  EXPECT_EQ(out.lateral, LateralCommand::start);
  EXPECT_EQ(strategy_->stage(), Stage::action);
  const auto status = sent<MergeStatus>(out);
  ASSERT_EQ(status.size(), 1U);
  EXPECT_EQ(status[0].phase, MergePhase::started);
  EXPECT_EQ(status[0].reason, StatusReason::direct_gap);
  EXPECT_TRUE(sent<MergeRequest>(out).empty());
  ASSERT_EQ(sent<MergeIntent>(signal_).size(), 1U);  // the turn signal came on a step before
  EXPECT_TRUE(sent<MergeIntent>(out).empty());
}

TEST_F(StrategyTest, TheFirstStepOnlyShowsTheTurnSignal) {
  strategy_ = make_strategy(StrategySetup{StrategyKind::new_strategy, "ego", 1, 2, params_});
  scene(50.0, 120.0, {});  // Eq 2 holds: a direct merge, but not before the intent has been heard
  const auto first = step({});
  EXPECT_EQ(first.lateral, LateralCommand::keep);
  ASSERT_EQ(sent<MergeIntent>(first).size(), 1U);
  EXPECT_EQ(sent<MergeIntent>(first)[0].since, Time{});
  EXPECT_TRUE(sent<MergeStatus>(first).empty());
  scene(50.0, 120.0, milliseconds{100});
  EXPECT_EQ(step(milliseconds{100}).lateral, LateralCommand::start);
}

TEST_F(StrategyTest, NewStrategyAsksF2WhenOnlyEq3Holds) {
  make(StrategyKind::new_strategy);
  scene(50.0, 50.0, {});
  const auto out = step({});
  EXPECT_EQ(out.lateral, LateralCommand::keep);
  EXPECT_EQ(strategy_->stage(), Stage::negotiation);
  const auto requests = sent<MergeRequest>(out);
  ASSERT_EQ(requests.size(), 1U);
  EXPECT_EQ(requests[0].from, "ego");
  EXPECT_EQ(requests[0].to, "f2");
  EXPECT_EQ(requests[0].target_lane, 2);
  EXPECT_NEAR(requests[0].gap_m, 50.0, 1e-9);
  EXPECT_EQ(strategy_->stats().requests_sent, 1U);
}

TEST_F(StrategyTest, NewStrategyDoesNotAskInsideTheForbiddenArea) {
  make(StrategyKind::new_strategy);
  scene(50.0, 29.0, {});  // 29 < F(f2,ego) = 29.524
  const auto out = step({});
  EXPECT_TRUE(sent<MergeRequest>(out).empty());
  EXPECT_EQ(strategy_->stage(), Stage::longitudinal_adjustment);
}

TEST_F(StrategyTest, ConsentStartsTheMove) {
  make(StrategyKind::new_strategy);
  scene(50.0, 50.0, {});
  const RequestId id = sent<MergeRequest>(step({}))[0].request_id;
  MergeResponse yes;
  yes.request_id = id;
  yes.from = "f2";
  yes.to = "ego";
  yes.decision = Decision::consent;
  scene(50.0, 50.0, milliseconds{100});
  const auto out = step(milliseconds{100}, {yes});
  EXPECT_EQ(out.lateral, LateralCommand::start);
  EXPECT_EQ(sent<MergeStatus>(out).at(0).reason, StatusReason::consented);
  EXPECT_EQ(sent<MergeStatus>(out).at(0).request_id, id);
  EXPECT_EQ(strategy_->stats().consented, 1U);
}

TEST_F(StrategyTest, RejectMakesTheNegotiableAreaForbidden) {
  make(StrategyKind::new_strategy);
  scene(50.0, 50.0, {});
  const RequestId id = sent<MergeRequest>(step({}))[0].request_id;
  MergeResponse no;
  no.request_id = id;
  no.from = "f2";
  no.to = "ego";
  no.decision = Decision::reject;
  scene(50.0, 50.0, milliseconds{100});
  step(milliseconds{100}, {no});
  EXPECT_EQ(strategy_->stage(), Stage::longitudinal_adjustment);
  EXPECT_EQ(strategy_->stats().rejected, 1U);
  // The same f2, the same gap: no second request.
  for (int k = 2; k < 40; ++k) {
    scene(50.0, 50.0, milliseconds{100 * k});
    EXPECT_TRUE(sent<MergeRequest>(step(milliseconds{100 * k})).empty()) << "step " << k;
  }
}

TEST_F(StrategyTest, SilenceFromALiveSteadyF2IsAcquiescenceAtExactlyThreeSeconds) {
  make(StrategyKind::new_strategy);
  scene(50.0, 50.0, {});
  step({});
  for (int k = 1; k < 30; ++k) {  // 0.1 s .. 2.9 s: still waiting
    scene(50.0, 50.0, milliseconds{100 * k});
    EXPECT_EQ(step(milliseconds{100 * k}).lateral, LateralCommand::keep) << "step " << k;
    EXPECT_EQ(strategy_->stage(), Stage::negotiation);
  }
  scene(50.0, 50.0, seconds{3});
  const auto out = step(seconds{3});
  EXPECT_EQ(out.lateral, LateralCommand::start);
  EXPECT_EQ(sent<MergeStatus>(out).at(0).reason, StatusReason::acquiesced);
  EXPECT_EQ(strategy_->stats().acquiesced, 1U);
}

TEST_F(StrategyTest, SilenceFromAStaleF2IsNeverAcquiescence) {
  make(StrategyKind::new_strategy);
  scene(50.0, 50.0, {});
  step({});
  // f2's state stops at t = 0 (freshness 0.5 s): at 0.5 s it is still fresh, at 0.6 s it is stale and the session
  // is aborted at once, with the reason on the wire; nothing is ever taken as acquiescence.
  for (int k = 1; k <= 30; ++k) {
    perceived_["l2"].state.stamp = milliseconds{100 * k};
    const auto out = step(milliseconds{100 * k});
    EXPECT_EQ(out.lateral, LateralCommand::keep) << "step " << k;
    const auto statuses = sent<MergeStatus>(out);
    if (k < 6) {
      EXPECT_EQ(strategy_->stage(), Stage::negotiation) << "step " << k;
      EXPECT_TRUE(statuses.empty()) << "step " << k;
    }
    if (k == 6) {
      ASSERT_EQ(statuses.size(), 1U);
      EXPECT_EQ(statuses[0].phase, MergePhase::declined);
      EXPECT_EQ(statuses[0].reason, StatusReason::peer_lost);
    }
  }
  EXPECT_EQ(strategy_->stage(), Stage::longitudinal_adjustment);
  EXPECT_EQ(strategy_->stats().acquiesced, 0U);
  EXPECT_EQ(strategy_->stats().unsafe_silence, 0U);
  EXPECT_EQ(strategy_->stats().cancelled, 1U);
}

TEST_F(StrategyTest, ImplicitRejectWhenF2AcceleratesDuringTheWindow) {
  make(StrategyKind::new_strategy);
  scene(50.0, 50.0, {});
  step({});
  scene(50.0, 50.0, milliseconds{100}, 1.0);
  step(milliseconds{100});
  EXPECT_EQ(strategy_->stats().rejected, 1U);
  EXPECT_EQ(strategy_->stage(), Stage::longitudinal_adjustment);
}

TEST_F(StrategyTest, RssNeedsItsOwnLongerGapAndNeverNegotiates) {
  make(StrategyKind::rss);
  scene(50.0, 120.0, {});  // enough for Eq 2, not for RSS front (70.687 m)
  auto out = step({});
  EXPECT_EQ(out.lateral, LateralCommand::keep);
  EXPECT_TRUE(sent<MergeRequest>(out).empty());
  EXPECT_TRUE(sent<MergeIntent>(out).empty());  // RSS shows no intent before it moves
  scene(71.0, 109.0, milliseconds{100});
  out = step(milliseconds{100});
  EXPECT_EQ(out.lateral, LateralCommand::start);
  EXPECT_EQ(sent<MergeStatus>(out).at(0).reason, StatusReason::rss_gap);
  EXPECT_EQ(sent<MergeIntent>(out).size(), 1U);
}

// Section 6.2.1: f2 accelerates after the move has started.
class F2AcceleratesTest : public StrategyTest, public ::testing::WithParamInterface<StrategyKind> {};

TEST_P(F2AcceleratesTest, NotYetInTheTargetLaneStopsMerging) {
  make(GetParam());
  scene(75.0, 120.0, {});
  ASSERT_EQ(step({}).lateral, LateralCommand::start);
  ego_.target_lane = 2;
  ego_.lateral_progress = 0.1;  // below lane_entry_progress 0.25
  scene(75.0, 100.0, milliseconds{400}, 2.0);
  const auto out = step(milliseconds{400});
  EXPECT_EQ(out.lateral, LateralCommand::return_);
  EXPECT_EQ(strategy_->stage(), Stage::returning);
  EXPECT_EQ(sent<MergeStatus>(out).at(0).phase, MergePhase::returned);
  EXPECT_EQ(sent<MergeStatus>(out).at(0).reason, StatusReason::f2_accelerated);
}

TEST_P(F2AcceleratesTest, PartlyInWithSpaceAheadAcceleratesLikeF2AndCompletes) {
  make(GetParam());
  scene(75.0, 120.0, {});
  ASSERT_EQ(step({}).lateral, LateralCommand::start);
  ego_.target_lane = 2;
  ego_.lateral_progress = 0.5;
  scene(75.0, 100.0, milliseconds{2000}, 1.5);
  const auto out = step(milliseconds{2000});
  EXPECT_EQ(out.lateral, LateralCommand::keep);
  EXPECT_EQ(strategy_->stage(), Stage::action);
  EXPECT_GE(out.accel_mps2, 1.5);
}

TEST_P(F2AcceleratesTest, PartlyInWithoutSpaceAheadReturnsWithEq10) {
  make(GetParam());
  scene(75.0, 120.0, {});
  ASSERT_EQ(step({}).lateral, LateralCommand::start);
  ego_.target_lane = 2;
  ego_.lateral_progress = 0.5;
  scene(8.0, 60.0, milliseconds{2000}, 1.5);  // l2 only 8 m ahead: no room to speed up
  const auto out = step(milliseconds{2000});
  EXPECT_EQ(out.lateral, LateralCommand::return_);
  const auto& s = strategy_->stats();
  ASSERT_TRUE(s.elude_time_s && s.return_time_needed_s);
  // Eq 10 with v_ego = v_f2: t_elude = sqrt(F(f2,ego) / a) - rho = sqrt(29.524 / 1.5) - 0.1 = 4.3365 s.
  EXPECT_NEAR(*s.elude_time_s, std::sqrt(29.523809523809526 / 1.5) - 0.1, 1e-9);
  EXPECT_NEAR(*s.return_time_needed_s, 0.5 * 4.0, 1e-12);  // half-way back at 4 s per full move
  EXPECT_GT(*s.elude_time_s, *s.return_time_needed_s);
}

INSTANTIATE_TEST_SUITE_P(BothStrategies, F2AcceleratesTest,
                         ::testing::Values(StrategyKind::new_strategy, StrategyKind::rss),
                         [](const auto& param_info) { return std::string(to_string(param_info.param)); });

TEST_F(StrategyTest, CompletesWhenTheTargetLaneIsReached) {
  make(StrategyKind::new_strategy);
  scene(50.0, 120.0, {});
  step({});
  ego_.lane = 2;
  ego_.target_lane = 2;
  const auto out = step(seconds{4});
  EXPECT_EQ(strategy_->stage(), Stage::completed);
  EXPECT_TRUE(strategy_->finished());
  EXPECT_EQ(sent<MergeStatus>(out).at(0).phase, MergePhase::completed);
  ASSERT_TRUE(strategy_->stats().completed_at);
  EXPECT_EQ(*strategy_->stats().completed_at, seconds{4});
  const auto intent = sent<MergeIntent>(out);
  ASSERT_EQ(intent.size(), 1U);
  EXPECT_FALSE(intent[0].active);
}

TEST_F(StrategyTest, GiveUpAbortsWithAStatus) {
  make(StrategyKind::new_strategy);
  scene(50.0, 50.0, {});
  step({});
  strategy_->give_up(milliseconds{100});
  const auto out = step(milliseconds{100});
  EXPECT_EQ(strategy_->stage(), Stage::aborted);
  EXPECT_EQ(sent<MergeStatus>(out).at(0).reason, StatusReason::gave_up);
}

TEST_F(StrategyTest, IgnoredResponsesAreCounted) {
  make(StrategyKind::new_strategy);
  scene(50.0, 50.0, {});
  const RequestId id = sent<MergeRequest>(step({}))[0].request_id;
  MergeResponse stray;
  stray.request_id = id + 100;
  stray.from = "f2";
  stray.to = "ego";
  MergeResponse forged;
  forged.request_id = id;
  forged.from = "mallory";
  forged.to = "ego";
  scene(50.0, 50.0, milliseconds{100});
  step(milliseconds{100}, {stray, forged});
  EXPECT_EQ(strategy_->stats().responses_ignored, 2U);
  EXPECT_EQ(strategy_->stage(), Stage::negotiation);
}

}  // namespace
}  // namespace row
