// Closed loop: both strategies merge into 400 veh/h without a collision, and on the same seeds the new strategy
// merges sooner on average (Section 5.2).
#include <gtest/gtest.h>

#include "row/sim/merge_trial.hpp"

namespace row::sim {
namespace {

constexpr int kSeeds = 40;

struct Summary {
  int completed = 0;
  int collisions = 0;
  double mean_time_s = 0.0;
};

Summary run(StrategyKind kind, double flow, double consent) {
  MergeTrialSetup s;
  s.strategy = kind;
  s.flow_veh_h = flow;
  s.consent_probability = consent;
  Summary out;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto r = run_merge_trial(s, static_cast<std::uint64_t>(seed));
    out.completed += r.completed;
    out.collisions += static_cast<int>(r.collisions.size());
    out.mean_time_s += r.time_cost_s / kSeeds;
  }
  return out;
}

TEST(MergeTrial, BothStrategiesMergeAt400WithoutCollisionAndNewIsSooner) {
  const Summary fresh = run(StrategyKind::new_strategy, 400.0, 0.5);
  const Summary rss = run(StrategyKind::rss, 400.0, 0.5);
  EXPECT_EQ(fresh.collisions, 0);
  EXPECT_EQ(rss.collisions, 0);
  EXPECT_EQ(fresh.completed, kSeeds);
  EXPECT_EQ(rss.completed, kSeeds);
  EXPECT_LT(fresh.mean_time_s, rss.mean_time_s);
  RecordProperty("new_mean_time_s", std::to_string(fresh.mean_time_s));
  RecordProperty("rss_mean_time_s", std::to_string(rss.mean_time_s));
}

TEST(MergeTrial, NoCollisionsAtHighFlowWithEveryResponder) {
  for (auto responder : {ResponderKind::rational, ResponderKind::probabilistic, ResponderKind::human}) {
    MergeTrialSetup s;
    s.flow_veh_h = 1400.0;
    s.responder = responder;
    s.consent_probability = 0.5;
    s.time_cap = std::chrono::seconds{120};
    for (int seed = 1; seed <= 15; ++seed) {
      const auto r = run_merge_trial(s, static_cast<std::uint64_t>(seed));
      EXPECT_TRUE(r.collisions.empty()) << to_string(responder) << " seed " << seed << ": " << r.collisions[0].rear
                                        << " hit " << r.collisions[0].front;
    }
  }
}

TEST(MergeTrial, SameSeedSameResult) {
  MergeTrialSetup s;
  s.flow_veh_h = 1200.0;
  s.consent_probability = 0.5;
  const auto a = run_merge_trial(s, 17);
  const auto b = run_merge_trial(s, 17);
  EXPECT_EQ(a.time_cost_s, b.time_cost_s);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.stats.requests_sent, b.stats.requests_sent);
  EXPECT_EQ(a.stats.consented, b.stats.consented);
}

TEST(MergeTrial, ConsentEveryTimeIsNeverSlowerThanNever) {
  const Summary always = run(StrategyKind::new_strategy, 1200.0, 1.0);
  const Summary never = run(StrategyKind::new_strategy, 1200.0, 0.0);
  EXPECT_LE(always.mean_time_s, never.mean_time_s);
  EXPECT_EQ(always.collisions + never.collisions, 0);
}

}  // namespace
}  // namespace row::sim
