// The negotiation-failure trial of Section 6.3: f2 accelerates after acquiescing. Deterministic for a seed; a late
// or zero acceleration lets the ego complete (State 1); an early, hard one makes it go back (State 2); the states
// of a batch of drawn trials partition the trials that merged.
#include <gtest/gtest.h>

#include <array>

#include "row/sim/failure_trial.hpp"

namespace row::sim {
namespace {

FailureTrialSetup fixed(StrategyKind kind, double flow, double f2_speed, double start_s, double accel) {
  FailureTrialSetup s;
  s.strategy = kind;
  s.flow_veh_h = flow;
  s.f2_speed_mps = f2_speed;
  s.accel_start_s = start_s;
  s.accel_mps2 = accel;
  s.time_cap = std::chrono::seconds{120};
  return s;
}

TEST(FailureTrial, DrawIsFromTheSeedAndWithinTheRanges) {
  FailureTrialSetup a, b, c;
  draw_failure(a, 7);
  draw_failure(b, 7);
  draw_failure(c, 8);
  EXPECT_EQ(a.f2_speed_mps, b.f2_speed_mps);
  EXPECT_EQ(a.accel_start_s, b.accel_start_s);
  EXPECT_EQ(a.accel_mps2, b.accel_mps2);
  EXPECT_NE(a.f2_speed_mps, c.f2_speed_mps);
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    FailureTrialSetup s;
    draw_failure(s, seed);
    EXPECT_GE(s.f2_speed_mps, 10.0);
    EXPECT_LT(s.f2_speed_mps, 25.0);
    EXPECT_GE(s.accel_start_s, 0.0);
    EXPECT_LT(s.accel_start_s, 4.0);
    EXPECT_GE(s.accel_mps2, 0.0);
    EXPECT_LT(s.accel_mps2, 2.0);
  }
}

TEST(FailureTrial, EveryTargetLaneVehicleCarriesTheFaultAndTheLaneRunsAtF2sSpeed) {
  const FailureTrialSetup s = fixed(StrategyKind::new_strategy, 1200.0, 13.5, 1.5, 0.7);
  const auto vehicles = failure_trial_vehicles(s, 3);
  ASSERT_GT(vehicles.size(), 2U);
  EXPECT_EQ(vehicles.front().setup.role, Role::merging);
  EXPECT_FALSE(vehicles.front().setup.fault.any());
  EXPECT_EQ(vehicles.front().setup.speed_mps, 20.0);
  for (std::size_t i = 1; i < vehicles.size(); ++i) {
    const auto& v = vehicles[i].setup;
    EXPECT_EQ(v.fault.kind, FaultKind::accelerate_after_consent) << v.id;
    EXPECT_EQ(v.fault.start_after, from_seconds(1.5));
    EXPECT_EQ(v.fault.accel_mps2, 0.7);
    EXPECT_EQ(v.fault.up_to_speed_mps, 30.0);
    EXPECT_EQ(v.speed_mps, 13.5);
    EXPECT_EQ(v.responder, ResponderKind::human);
  }
}

TEST(FailureTrial, SameSetupAndSeedSameResult) {
  for (auto kind : {StrategyKind::new_strategy, StrategyKind::rss}) {
    FailureTrialSetup s = fixed(kind, 1200.0, 0, 0, 0);
    draw_failure(s, 11);
    const auto a = run_failure_trial(s, 11);
    const auto b = run_failure_trial(s, 11);
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.time_cost_s, b.time_cost_s);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.stats.returns, b.stats.returns);
    EXPECT_EQ(a.stats.started_at, b.stats.started_at);
  }
}

// No acceleration at all, or one that starts only after the 4 s move is over: the ego completes.
TEST(FailureTrial, NoOrLateAccelerationCompletes) {
  for (auto kind : {StrategyKind::new_strategy, StrategyKind::rss}) {
    for (const auto& [start, accel] : std::array<std::pair<double, double>, 2>{{{0.0, 0.0}, {4.5, 2.0}}}) {
      const auto r = run_failure_trial(fixed(kind, 600.0, 20.0, start, accel), 1);
      EXPECT_EQ(r.state, FailureState::completed) << to_string(kind) << " start " << start << " accel " << accel;
      EXPECT_EQ(r.stats.returns, 0U);
      EXPECT_TRUE(r.collisions.empty());
      ASSERT_TRUE(r.stats.started_at.has_value());
      ASSERT_TRUE(r.stats.completed_at.has_value());
    }
  }
}

// f2 accelerates hard at once (detected before the ego has entered L2, 6.2.1 i): the ego goes back to L1.
TEST(FailureTrial, ImmediateHardAccelerationReturns) {
  for (auto kind : {StrategyKind::new_strategy, StrategyKind::rss}) {
    const auto r = run_failure_trial(fixed(kind, 600.0, 20.0, 0.0, 2.0), 1);
    EXPECT_EQ(r.state, FailureState::returned) << to_string(kind);
    EXPECT_GE(r.stats.returns, 1U);
    EXPECT_TRUE(r.collisions.empty());
    EXPECT_EQ(r.stats.last_reason, StatusReason::f2_accelerated);
  }
}

// On the way back the ego still occupies L2 and keeps out of l2's forbidden area: with a fast search speed
// (12.27 m/s, the calibrated one) its adjustment once pushed it into l2 on the way back (Table 2 trial 149 of the new
// strategy at 600 veh/h: `row experiment failure-trial --strategy new --flow 600 --index 149 --drop-back 12.27`).
TEST(FailureTrial, TheWayBackKeepsOutOfL2) {
  FailureTrialSetup s;
  s.strategy = StrategyKind::new_strategy;
  s.flow_veh_h = 600.0;
  s.params.drop_back_speed_delta_mps = 12.27;
  constexpr std::uint64_t seed = 7814263641135948594ULL;
  draw_failure(s, seed);
  ASSERT_NEAR(s.accel_start_s, 0.83, 0.005);  // the drawn fault of that trial
  ASSERT_NEAR(s.accel_mps2, 1.48, 0.005);
  const auto r = run_failure_trial(s, seed);
  EXPECT_TRUE(r.collisions.empty()) << r.collisions.front().rear << " hit " << r.collisions.front().front;
  EXPECT_EQ(r.state, FailureState::returned);
  EXPECT_EQ(r.stats.returns, 1U);
}

// Table 2 trials 638 and 488 of the new strategy at 1200 veh/h (`row experiment failure-trial --strategy new --flow
// 1200 --index 638`, seed 1): f2 accelerates into the move and the ego goes back. On the way back, while it still
// occupied L2, the adjustment slowed it towards the search speed (lane speed - drop_back_speed_delta_mps) in front
// of the accelerating f2, which hit it (638 at 12.27 m/s, 488 at 12.27 and at 3 m/s). It no longer slows down for
// the search until it is back in its own lane.
TEST(FailureTrial, TheWayBackDoesNotSlowDownInFrontOfF2) {
  struct Case {
    std::uint64_t seed;
    double drop_back_mps;
  };
  for (const Case c : {Case{16814390598340018475ULL, 12.27}, Case{15579815426576281909ULL, 12.27},
                       Case{15579815426576281909ULL, 3.0}}) {
    FailureTrialSetup s;
    s.strategy = StrategyKind::new_strategy;
    s.flow_veh_h = 1200.0;
    s.params.drop_back_speed_delta_mps = c.drop_back_mps;
    draw_failure(s, c.seed);
    const auto r = run_failure_trial(s, c.seed);
    EXPECT_TRUE(r.collisions.empty()) << c.seed << " at " << c.drop_back_mps << ": " << r.collisions.front().rear
                                      << " hit " << r.collisions.front().front;
    EXPECT_EQ(r.state, FailureState::returned) << c.seed << " at " << c.drop_back_mps;
    EXPECT_EQ(r.stats.returns, 1U);
  }
}

// A batch of drawn trials: every trial has one state; those that merged are split among States 1-3.
TEST(FailureTrial, StatesPartitionTheTrials) {
  for (auto kind : {StrategyKind::new_strategy, StrategyKind::rss}) {
    std::array<int, 4> count{};
    constexpr int kTrials = 30;
    for (std::uint64_t seed = 1; seed <= kTrials; ++seed) {
      FailureTrialSetup s = fixed(kind, 1200.0, 0, 0, 0);
      draw_failure(s, seed);
      const auto r = run_failure_trial(s, seed);
      ++count[static_cast<std::size_t>(r.state)];
      if (r.state != FailureState::no_merge) {
        EXPECT_TRUE(r.stats.started_at.has_value());
      }
      EXPECT_EQ(r.state == FailureState::collision, !r.collisions.empty());
    }
    const int merged = count[1] + count[2] + count[3];
    EXPECT_EQ(count[0] + merged, kTrials);
    ASSERT_GT(merged, 0) << to_string(kind);
    const double sum = static_cast<double>(count[1]) / merged + static_cast<double>(count[2]) / merged +
                       static_cast<double>(count[3]) / merged;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_GT(count[1], 0) << to_string(kind);
    EXPECT_GT(count[2], 0) << to_string(kind);
  }
}

}  // namespace
}  // namespace row::sim
