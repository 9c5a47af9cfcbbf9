#include "row/experiment/failure.hpp"

#include <cmath>

namespace row::experiment {
namespace {

// The tag of Table 2 keys (bits 48-63): distinct from every point_key, whose strategy field is 0 or 1.
constexpr std::uint64_t table2_tag = 0x7AB2;

}  // namespace

std::vector<FailurePoint> table2_points() {
  std::vector<FailurePoint> out;
  for (const double f : {600.0, 1200.0}) {
    for (const auto s : {StrategyKind::new_strategy, StrategyKind::rss}) out.push_back({s, f});
  }
  return out;
}

std::uint64_t failure_point_key(const FailurePoint& point) noexcept {
  return (table2_tag << 48U) | static_cast<std::uint64_t>(std::llround(point.flow_veh_h));
}

sim::FailureTrialSetup failure_setup(const sim::FailureTrialSetup& base, const FailurePoint& point,
                                     std::uint64_t seed) {
  sim::FailureTrialSetup s = base;
  s.strategy = point.strategy;
  s.flow_veh_h = point.flow_veh_h;
  sim::draw_failure(s, seed);
  return s;
}

FailureResults run_failures(const sim::FailureTrialSetup& base, const std::vector<FailurePoint>& points,
                            std::size_t trials, RunnerOptions options) {
  FailureResults r;
  r.points = points;
  r.trials = trials;
  options.point_keys.clear();
  for (const auto& p : points) options.point_keys.push_back(failure_point_key(p));
  r.outcomes = run_trials<FailureOutcome>(
      points.size(), trials, options, [&](std::size_t point, std::size_t, std::uint64_t seed) {
        const auto t = sim::run_failure_trial(failure_setup(base, points[point], seed), seed);
        return FailureOutcome{t.state, t.time_cost_s};
      });
  return r;
}

Table2Row table2_row(const std::string& strategy, double flow_veh_h, const std::vector<FailureOutcome>& outcomes) {
  Table2Row row;
  row.strategy = strategy;
  row.flow_veh_h = flow_veh_h;
  row.trials = outcomes.size();
  std::size_t counts[4] = {0, 0, 0, 0};
  for (const auto& o : outcomes) ++counts[static_cast<std::size_t>(o.state)];
  row.no_merge = counts[0];
  const std::size_t merged = outcomes.size() - counts[0];
  if (merged > 0) {
    const double n = static_cast<double>(merged);
    row.state1_share = static_cast<double>(counts[1]) / n;
    row.state2_share = static_cast<double>(counts[2]) / n;
    row.state3_share = static_cast<double>(counts[3]) / n;
  }
  return row;
}

std::vector<Table2Row> table2_rows(const FailureResults& results) {
  std::vector<Table2Row> out;
  for (std::size_t i = 0; i < results.points.size(); ++i) {
    const auto first = results.outcomes.begin() + static_cast<std::ptrdiff_t>(i * results.trials);
    const std::vector<FailureOutcome> of(first, first + static_cast<std::ptrdiff_t>(results.trials));
    out.push_back(
        table2_row(results.points[i].strategy == StrategyKind::rss ? "rss" : "new", results.points[i].flow_veh_h, of));
  }
  return out;
}

const std::vector<PaperTable2Cell>& paper_table2() {
  static const std::vector<PaperTable2Cell> cells{{"new", 600.0, 92.28, 7.72, 0.0},
                                                  {"rss", 600.0, 72.14, 27.86, 0.0},
                                                  {"new", 1200.0, 73.38, 26.58, 0.04},
                                                  {"rss", 1200.0, 54.32, 45.62, 0.06}};
  return cells;
}

std::vector<LossPoint> loss_grid(const std::vector<StrategyArm>& arms, const std::vector<double>& losses,
                                 double flow_veh_h) {
  std::vector<LossPoint> out;
  for (const auto& a : arms) {
    for (const double l : losses) out.push_back({a, flow_veh_h, l});
  }
  return out;
}

sim::MergeTrialSetup loss_setup(const sim::MergeTrialSetup& base, const LossPoint& point) {
  sim::MergeTrialSetup s = trial_setup(base, {point.arm, point.flow_veh_h});
  s.channel_faults = {};
  for (auto& t : s.channel_faults.topics) t.drop = point.loss;
  return s;
}

LossResults run_loss(const sim::MergeTrialSetup& base, const std::vector<LossPoint>& points, std::size_t trials,
                     RunnerOptions options) {
  LossResults r;
  r.points = points;
  r.trials = trials;
  std::vector<sim::MergeTrialSetup> setups;
  options.point_keys.clear();
  for (const auto& p : points) {
    setups.push_back(loss_setup(base, p));
    options.point_keys.push_back(point_key({p.arm, p.flow_veh_h}));
  }
  r.outcomes =
      run_trials<LossOutcome>(points.size(), trials, options, [&](std::size_t point, std::size_t, std::uint64_t seed) {
        const auto t = sim::run_merge_trial(setups[point], seed);
        return LossOutcome{outcome_of(t),           t.stats.requests_sent,
                           t.stats.acquiesced,      static_cast<std::uint32_t>(t.violations.size()),
                           t.stats.requests_resent, t.stats.echo_answers,
                           t.stats.unanswered};
      });
  return r;
}

std::vector<LossRow> loss_rows(const LossResults& results) {
  std::vector<LossRow> out;
  for (std::size_t i = 0; i < results.points.size(); ++i) {
    const auto first = results.outcomes.begin() + static_cast<std::ptrdiff_t>(i * results.trials);
    std::vector<TrialOutcome> of;
    LossRow row;
    for (auto it = first; it != first + static_cast<std::ptrdiff_t>(results.trials); ++it) {
      of.push_back(it->outcome);
      row.requests += it->requests;
      row.acquiesced += it->acquiesced;
      row.violations += it->violations;
      row.resent += it->resent;
      row.echo_answers += it->echo_answers;
      row.unanswered += it->unanswered;
    }
    const TimeSummary t = summarize_time(of);
    row.strategy = results.points[i].arm.strategy == StrategyKind::rss ? "rss" : "new";
    row.loss = results.points[i].loss;
    row.trials = of.size();
    row.completed_share = of.empty() ? 0.0 : 1.0 - t.capped_share;
    for (const auto& o : of) row.collisions += o.collided ? 1 : 0;
    row.mean_time_s = t.mean_s;
    out.push_back(row);
  }
  return out;
}

}  // namespace row::experiment
