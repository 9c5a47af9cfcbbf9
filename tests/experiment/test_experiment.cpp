// The experiment runner and its statistics: seeds by place, results by index (the same for any thread count),
// mean / 95 % interval / capped share against hand-computed values, success rates at the budget's boundary, the
// CSV round trip, and a trial written as a scenario reproducing the in-process world.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>
#include <stdexcept>

#include "row/experiment/failure.hpp"
#include "row/experiment/lane_change.hpp"
#include "row/experiment/report.hpp"
#include "row/experiment/runner.hpp"
#include "row/experiment/statistics.hpp"
#include "row/experiment/trial_scenario.hpp"

namespace row::experiment {
namespace {

constexpr double kTol = 1e-12;

TEST(SplitMix64, KnownValues) {
  // The reference outputs of SplitMix64 seeded 0 (Vigna's splitmix64.c): x += golden, then the finaliser.
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(splitmix64(0x9E3779B97F4A7C15ULL), 0x6E789E6AA1B965F4ULL);
}

TEST(TrialSeed, DependsOnEveryPartAndNothingElse) {
  EXPECT_EQ(trial_seed(1, 2, 3), trial_seed(1, 2, 3));
  std::set<std::uint64_t> seen;
  for (std::uint64_t base : {1ULL, 2ULL}) {
    for (std::uint64_t point = 0; point < 20; ++point) {
      for (std::uint64_t trial = 0; trial < 50; ++trial) seen.insert(trial_seed(base, point, trial));
    }
  }
  EXPECT_EQ(seen.size(), 2U * 20U * 50U);
  EXPECT_NE(trial_seed(1, 2, 3), trial_seed(1, 3, 2));  // not symmetric in point and trial
}

TEST(Runner, EveryIndexExactlyOnce) {
  for (unsigned threads : {1U, 2U, 7U}) {
    std::vector<std::atomic<int>> hits(1000);
    for_each_index(hits.size(), threads, [&](std::size_t i) { ++hits[i]; });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1) << threads << " threads";
  }
  for_each_index(0, 4, [](std::size_t) { FAIL() << "no index for an empty run"; });
}

TEST(Runner, ResultsByIndexWhateverTheThreadCount) {
  auto fn = [](std::size_t point, std::size_t trial, std::uint64_t seed) {
    return std::to_string(point) + "/" + std::to_string(trial) + ":" + std::to_string(seed);
  };
  RunnerOptions one{1, 42, nullptr, {}};
  RunnerOptions four{4, 42, nullptr, {}};
  const auto a = run_trials<std::string>(5, 37, one, fn);
  const auto b = run_trials<std::string>(5, 37, four, fn);
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.size(), 5U * 37U);
  EXPECT_EQ(a[2 * 37 + 3], "2/3:" + std::to_string(trial_seed(42, 2, 3)));
}

TEST(Runner, PointKeysReplaceIndicesInTheSeed) {
  RunnerOptions o{3, 9, nullptr, {100, 200}};
  const auto seeds = run_trials<std::uint64_t>(2, 4, o, [](std::size_t, std::size_t, std::uint64_t s) { return s; });
  EXPECT_EQ(seeds[1 * 4 + 2], trial_seed(9, 200, 2));
}

TEST(Runner, AnExceptionReachesTheCaller) {
  EXPECT_THROW(for_each_index(100, 3,
                              [](std::size_t i) {
                                if (i == 57) throw std::runtime_error("trial 57");
                              }),
               std::runtime_error);
}

class CountingProgress final : public ProgressSink {
 public:
  void advanced(std::size_t done, std::size_t total) override {
    last_done = done;
    total_seen = total;
  }
  void point_done(std::size_t point) override { points.insert(point); }
  void finished() override { ++finishes; }
  std::size_t last_done = 0, total_seen = 0;
  std::set<std::size_t> points;
  int finishes = 0;
};

TEST(Runner, ProgressSeesEveryPointAndTheEnd) {
  CountingProgress p;
  RunnerOptions o{3, 1, &p, {}};
  run_trials<int>(4, 25, o, [](std::size_t, std::size_t, std::uint64_t) { return 0; });
  EXPECT_EQ(p.last_done, 100U);
  EXPECT_EQ(p.total_seen, 100U);
  EXPECT_EQ(p.points, (std::set<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(p.finishes, 1);
}

std::vector<TrialOutcome> outcomes(std::initializer_list<std::pair<bool, double>> list) {
  std::vector<TrialOutcome> out;
  for (const auto& [completed, t] : list) out.push_back({completed, t, false});
  return out;
}

TEST(Statistics, MeanCi95CappedShareByHand) {
  // Times 10, 20, 30, 300 (the last capped): mean 90; deviations -80 -70 -60 210: squares 6400 + 4900 + 3600 +
  // 44100 = 59000; s = sqrt(59000 / 3) = 140.2379; ci95 = 1.96 * s / 2 = 137.4331.
  const auto s = summarize_time(outcomes({{true, 10}, {true, 20}, {true, 30}, {false, 300}}));
  EXPECT_EQ(s.trials, 4U);
  EXPECT_NEAR(s.mean_s, 90.0, kTol);
  EXPECT_NEAR(s.ci95_s, 1.96 * std::sqrt(59000.0 / 3.0) / 2.0, 1e-9);
  EXPECT_NEAR(s.ci95_s, 137.4331, 1e-4);
  EXPECT_NEAR(s.capped_share, 0.25, kTol);
}

TEST(Statistics, DegenerateInputs) {
  const auto none = summarize_time({});
  EXPECT_EQ(none.trials, 0U);
  EXPECT_EQ(none.mean_s, 0.0);
  const auto one = summarize_time(outcomes({{true, 42}}));
  EXPECT_NEAR(one.mean_s, 42.0, kTol);
  EXPECT_EQ(one.ci95_s, 0.0);  // no spread from one trial
  const auto same = summarize_time(outcomes({{true, 5}, {true, 5}, {true, 5}}));
  EXPECT_NEAR(same.ci95_s, 0.0, kTol);
  EXPECT_EQ(success_rate({}, 60.0), 0.0);
}

TEST(Statistics, SuccessRateAtTheBudgetBoundary) {
  const auto t = outcomes({{true, 19.9}, {true, 20.0}, {true, 20.1}, {false, 20.0}});
  EXPECT_NEAR(success_rate(t, 19.9), 0.25, kTol);
  EXPECT_NEAR(success_rate(t, 20.0), 0.5, kTol);  // at the budget counts; a capped trial never does
  EXPECT_NEAR(success_rate(t, 180.0), 0.75, kTol);
}

TEST(Report, CsvRoundTrip) {
  std::vector<Fig9Row> rows{{"rss", 0, 1200, 10, 123.456, 7.891, 0.1}, {"new", 0.25, 200, 10, 30.5, 1.0, 0}};
  const std::string text = to_csv(rows);
  EXPECT_EQ(text,
            std::string(fig9_header) + "\nrss,0,1200,10,123.456,7.891,0.1000\nnew,0.25,200,10,30.500,1.000,0.0000\n");
  const auto parsed = std::get<std::vector<Fig9Row>>(parse_fig9_csv(text));
  ASSERT_EQ(parsed.size(), 2U);
  EXPECT_EQ(parsed[1].strategy, "new");
  EXPECT_NEAR(parsed[0].mean_time_s, 123.456, kTol);
  EXPECT_TRUE(std::holds_alternative<std::string>(parse_fig9_csv("strategy,nope\n")));
  EXPECT_TRUE(std::holds_alternative<std::string>(parse_fig9_csv(std::string(fig9_header) + "\nbus,0,1,1,1,1,1\n")));

  std::vector<Fig10Row> rows10{{"new", 1, 600, 20, 100, 0.75}};
  const auto parsed10 = std::get<std::vector<Fig10Row>>(parse_fig10_csv(to_csv(rows10)));
  ASSERT_EQ(parsed10.size(), 1U);
  EXPECT_NEAR(parsed10[0].success_rate, 0.75, kTol);
  EXPECT_NEAR(parsed10[0].budget_s, 20.0, kTol);
}

TEST(Report, ComparisonFindsTheRssCrossing) {
  // RSS 100 s at 1100, 140 s at 1200 veh/h: 120 s at 1150 veh/h.
  std::vector<Fig9Row> fig9{{"rss", 0, 1000, 10, 80, 1, 0},
                            {"rss", 0, 1100, 10, 100, 1, 0},
                            {"rss", 0, 1200, 10, 140, 1, 0},
                            {"new", 0.25, 1200, 10, 50, 1, 0}};
  const std::string md = comparison_markdown(fig9, {});
  EXPECT_NE(md.find("about 1150 veh/h"), std::string::npos) << md;
  EXPECT_NE(md.find("p = 0.25: 50.0 s"), std::string::npos) << md;
  EXPECT_NE(md.find("Table 2"), std::string::npos);
}

TEST(Table2, SharesOfTheTrialsThatMergedAndNoMergeApart) {
  using sim::FailureState;
  const std::vector<FailureOutcome> o{{FailureState::completed, 10},
                                      {FailureState::completed, 11},
                                      {FailureState::returned, 12},
                                      {FailureState::collision, 13},
                                      {FailureState::no_merge, 300}};
  const Table2Row r = table2_row("new", 600, o);
  EXPECT_EQ(r.trials, 5U);
  EXPECT_EQ(r.no_merge, 1U);
  EXPECT_NEAR(r.state1_share, 0.5, kTol);
  EXPECT_NEAR(r.state2_share, 0.25, kTol);
  EXPECT_NEAR(r.state3_share, 0.25, kTol);
  const Table2Row none = table2_row("rss", 1200, {{FailureState::no_merge, 300}});
  EXPECT_EQ(none.state1_share + none.state2_share + none.state3_share, 0.0);
}

TEST(Table2, CsvRoundTripAndComparisonBesideThePaper) {
  const std::vector<Table2Row> rows{{"new", 600, 100, 0.9, 0.1, 0.0, 2}, {"rss", 1200, 100, 0.5, 0.49, 0.01, 40}};
  const std::string text = to_csv(rows);
  EXPECT_EQ(text, std::string(table2_header) +
                      "\nnew,600,100,0.9000,0.1000,0.0000,2\nrss,1200,100,0.5000,0.4900,"
                      "0.0100,40\n");
  const auto parsed = std::get<std::vector<Table2Row>>(parse_table2_csv(text));
  ASSERT_EQ(parsed.size(), 2U);
  EXPECT_EQ(parsed[1].no_merge, 40U);
  EXPECT_NEAR(parsed[1].state3_share, 0.01, kTol);
  EXPECT_TRUE(std::holds_alternative<std::string>(
      parse_table2_csv(std::string(table2_header) + "\nnew,600,10,1,0,0,11\n")));  // no_merge > trials
  const std::string md = comparison_markdown({}, {}, rows);
  EXPECT_NE(md.find("600 veh/h, new: State 1 92.28 %, State 2 7.72 %, State 3 0 % | State 1 90.00 %, State 2 "
                    "10.00 %, State 3 0.00 % (of 98 trials that merged; 2 of 100 never started a move) | yes"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("1200 veh/h, RSS: State 1 54.32 %, State 2 45.62 %, State 3 0.06 % | State 1 50.00 %"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("600 veh/h, RSS: State 1 72.14 %, State 2 27.86 %, State 3 0 % | not run"), std::string::npos);
  EXPECT_NE(table2_text(rows).find("92.28"), std::string::npos);
}

TEST(Table2, KeysPairTheStrategiesAndDifferFromFig9) {
  const auto points = table2_points();
  ASSERT_EQ(points.size(), 4U);
  EXPECT_EQ(failure_point_key(points[0]), failure_point_key(points[1]));  // 600: new and rss, same trials
  EXPECT_NE(failure_point_key(points[0]), failure_point_key(points[2]));
  for (const auto& arm : paper_arms()) {
    for (const auto& p : points) EXPECT_NE(failure_point_key(p), point_key({arm, p.flow_veh_h}));
  }
  const sim::FailureTrialSetup a = failure_setup({}, points[0], 99), b = failure_setup({}, points[1], 99);
  EXPECT_EQ(a.f2_speed_mps, b.f2_speed_mps);
  EXPECT_EQ(b.strategy, StrategyKind::rss);
}

TEST(Table2, SameResultsOnOneAndTwoThreads) {
  sim::FailureTrialSetup base;
  base.time_cap = std::chrono::seconds{60};
  const std::vector<FailurePoint> points{{StrategyKind::new_strategy, 1200}, {StrategyKind::rss, 600}};
  RunnerOptions one{1, 3, nullptr, {}}, two{2, 3, nullptr, {}};
  const auto a = run_failures(base, points, 6, one);
  const auto b = run_failures(base, points, 6, two);
  ASSERT_EQ(a.outcomes.size(), 12U);
  for (std::size_t i = 0; i < a.outcomes.size(); ++i) {
    EXPECT_EQ(a.outcomes[i].state, b.outcomes[i].state) << i;
    EXPECT_EQ(a.outcomes[i].time_s, b.outcomes[i].time_s) << i;
  }
}

TEST(Loss, SetupDropsEveryTopicAndLossZeroIsFig9) {
  const LossPoint p{{StrategyKind::new_strategy, 0.5}, 1200, 0.2};
  const sim::MergeTrialSetup s = loss_setup({}, p);
  for (const auto& t : s.channel_faults.topics) EXPECT_EQ(t.drop, 0.2);
  EXPECT_EQ(s.consent_probability, 0.5);
  const std::vector<LossRow> rows{{"rss", 0.05, 10, 0.7, 1, 123.4, 12, 3, 2, 5, 4, 1}};
  const auto parsed = std::get<std::vector<LossRow>>(parse_loss_csv(to_csv(rows)));
  ASSERT_EQ(parsed.size(), 1U);
  EXPECT_NEAR(parsed[0].loss, 0.05, kTol);
  EXPECT_EQ(parsed[0].collisions, 1U);
  EXPECT_EQ(parsed[0].requests, 12U);
  EXPECT_EQ(parsed[0].acquiesced, 3U);
  EXPECT_EQ(parsed[0].violations, 2U);
  EXPECT_EQ(parsed[0].resent, 5U);
  EXPECT_EQ(parsed[0].echo_answers, 4U);
  EXPECT_EQ(parsed[0].unanswered, 1U);
  // Loss 0 runs exactly the Fig 9 trials of the arm at that flow.
  sim::MergeTrialSetup base;
  base.time_cap = std::chrono::seconds{60};
  RunnerOptions options{1, 4, nullptr, {}};
  const auto lossy = run_loss(base, {{{StrategyKind::new_strategy, 0.5}, 1200, 0.0}}, 3, options);
  const auto fig9 = run_lane_change(base, {{{StrategyKind::new_strategy, 0.5}, 1200}}, 3, options);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(lossy.outcomes[i].outcome.time_s, fig9.outcomes[i].time_s);
}

// Protocol version 2 (docs/protocol.md 2.2, 3.9): with half of every topic's samples lost, no answer is taken from
// silence (no acquiescence: every f2 of the trial negotiates), lost answers are recovered from f2's echo, and the
// referee sees no right-of-way violation. Version 1 acquiesced in about half of such trials' windows
// (docs/experiments.md, "Transport loss").
TEST(Loss, VersionTwoKeepsTheRightOfWayWithHalfTheSamplesLost) {
  sim::MergeTrialSetup base;
  RunnerOptions options{2, 5, nullptr, {}};
  const auto r = run_loss(base, {{{StrategyKind::new_strategy, 0.5}, 1200, 0.5}}, 40, options);
  const auto rows = loss_rows(r);
  ASSERT_EQ(rows.size(), 1U);
  EXPECT_GT(rows[0].requests, 40U);
  EXPECT_GT(rows[0].echo_answers + rows[0].resent, 0U) << "the loss must have hit the negotiation";
  EXPECT_EQ(rows[0].acquiesced, 0U);
  EXPECT_EQ(rows[0].violations, 0U);
  EXPECT_EQ(rows[0].collisions, 0U);
}

TEST(LaneChange, PointKeysAreDistinct) {
  std::set<std::uint64_t> keys;
  for (const auto& p : grid(paper_arms(), {200, 300, 600, 1200, 1600})) keys.insert(point_key(p));
  EXPECT_EQ(keys.size(), 6U * 5U);
}

TEST(LaneChange, SameResultsOnOneAndThreeThreads) {
  sim::MergeTrialSetup base;
  base.time_cap = std::chrono::seconds{60};
  const auto points = grid({{StrategyKind::rss, 0.0}, {StrategyKind::new_strategy, 0.5}}, {800.0});
  RunnerOptions o;
  o.base_seed = 7;
  o.threads = 1;
  const auto a = run_lane_change(base, points, 6, o);
  o.threads = 3;
  const auto b = run_lane_change(base, points, 6, o);
  ASSERT_EQ(a.outcomes.size(), 12U);
  for (std::size_t i = 0; i < a.outcomes.size(); ++i) {
    EXPECT_EQ(a.outcomes[i].completed, b.outcomes[i].completed) << i;
    EXPECT_EQ(a.outcomes[i].time_s, b.outcomes[i].time_s) << i;
  }
  // And trial 4 of the second point is run_merge_trial with its seed.
  const auto r = sim::run_merge_trial(trial_setup(base, points[1]), lane_change_trial_seed(7, points[1], 4));
  EXPECT_EQ(a.outcomes[6 + 4].time_s, r.time_cost_s);
}

TEST(TrialScenario, PlacesEveryVehicleWithItsSeed) {
  sim::MergeTrialSetup s;
  s.flow_veh_h = 1200;
  s.consent_probability = 0.25;
  const auto vehicles = sim::merge_trial_vehicles(s, 99);
  const std::string text = trial_scenario_text(s, 99, "t");
  std::size_t placed = 0;
  for (std::size_t at = text.find("vehicles {"); at != std::string::npos; at = text.find("vehicles {", at + 1))
    ++placed;
  EXPECT_EQ(placed, vehicles.size());
  EXPECT_NE(text.find("seed: " + std::to_string(vehicles.back().seed) + " }"), std::string::npos);
  EXPECT_NE(text.find("consent_probability: 0.25"), std::string::npos);
  // The world built from the listed vehicles is the trial's world.
  const sim::World w = sim::make_merge_world(s, 99);
  ASSERT_EQ(w.hosts().size(), vehicles.size());
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    EXPECT_EQ(w.hosts()[i].vehicle().setup().id, vehicles[i].setup.id);
    EXPECT_EQ(w.hosts()[i].vehicle().state().position_m, vehicles[i].setup.position_m);
  }
}

}  // namespace
}  // namespace row::experiment
