#pragma once
/// @file
/// @brief The safety experiments: Table 2 (Section 6.3, negotiation failure: f2 accelerates after acquiescing) and
/// a transport-loss sweep of the Section 5 lane change. Both on the in-process world, through the same runner as
/// Fig 9 / Fig 10 (deterministic whatever the thread count).
///
/// Seeds. A Table 2 point is keyed by its flow only (failure_point_key), so at a flow the new strategy and RSS meet
/// the same traffic and the same drawn fault, trial by trial (a paired comparison). A loss point is keyed as the
/// Fig 9 point of its arm at its flow (point_key), so its loss-0 row is exactly Fig 9's trials of that point.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "row/experiment/lane_change.hpp"
#include "row/experiment/runner.hpp"
#include "row/sim/failure_trial.hpp"

namespace row::experiment {

// --- Table 2 -------------------------------------------------------------------------------------------------------

struct FailurePoint {
  StrategyKind strategy = StrategyKind::new_strategy;
  double flow_veh_h = 1200.0;
};

/// The paper's Table 2 points: 600 and 1200 veh/h (outer), new and RSS (inner), in the table's order.
std::vector<FailurePoint> table2_points();

/// @return the seed identity of a Table 2 point: a tag and the flow (not the strategy, see the file comment).
std::uint64_t failure_point_key(const FailurePoint& point) noexcept;

/// @return the setup of one trial: `base` with the point's strategy and flow and the fault drawn from `seed`
/// (sim::draw_failure).
sim::FailureTrialSetup failure_setup(const sim::FailureTrialSetup& base, const FailurePoint& point, std::uint64_t seed);

/// One failure trial as the table sees it.
struct FailureOutcome {
  sim::FailureState state = sim::FailureState::no_merge;
  double time_s = 0.0;
};

struct FailureResults {
  std::vector<FailurePoint> points;
  std::size_t trials = 0;
  std::vector<FailureOutcome> outcomes;  ///< outcomes[point * trials + trial]
};

/// @brief Runs `trials` failure trials of every point; trial k of a point has seed
/// trial_seed(options.base_seed, failure_point_key(point), k). `options.point_keys` is set from the points.
FailureResults run_failures(const sim::FailureTrialSetup& base, const std::vector<FailurePoint>& points,
                            std::size_t trials, RunnerOptions options);

/// One row of table2.csv: strategy,flow_veh_h,trials,state1_share,state2_share,state3_share,no_merge
/// `trials` counts every trial run; the shares are of the trials that merged (trials - no_merge), so they sum to 1
/// (0 each when none merged); `no_merge` counts the trials whose ego never started a lateral move within the cap.
struct Table2Row {
  std::string strategy;  ///< "rss" or "new"
  double flow_veh_h = 0.0;
  std::size_t trials = 0;
  double state1_share = 0.0;
  double state2_share = 0.0;
  double state3_share = 0.0;
  std::size_t no_merge = 0;
};
inline constexpr const char* table2_header =
    "strategy,flow_veh_h,trials,state1_share,state2_share,state3_share,no_merge";

/// @return the shares of `outcomes` as a row (strategy and flow from the arguments).
Table2Row table2_row(const std::string& strategy, double flow_veh_h, const std::vector<FailureOutcome>& outcomes);
/// @return one row per point of `results`, in its order.
std::vector<Table2Row> table2_rows(const FailureResults& results);

std::string to_csv(const std::vector<Table2Row>& rows);
std::variant<std::vector<Table2Row>, std::string> parse_table2_csv(const std::string& text);
/// @return the rows as a fixed-width text table with the paper's numbers beside ours (for the terminal).
std::string table2_text(const std::vector<Table2Row>& rows);

/// The paper's Table 2 (percent): State 1, State 2, State 3, for (strategy "new"/"rss", flow 600/1200).
struct PaperTable2Cell {
  const char* strategy;
  double flow_veh_h;
  double state1_pct, state2_pct, state3_pct;
};
/// @return the paper's four cells, in table2_points() order.
const std::vector<PaperTable2Cell>& paper_table2();

// --- Transport loss ------------------------------------------------------------------------------------------------

struct LossPoint {
  StrategyArm arm;
  double flow_veh_h = 1200.0;
  double loss = 0.0;  ///< drop probability on every topic of every receiver
};

/// @return every arm at every loss (arms outer), at `flow_veh_h`.
std::vector<LossPoint> loss_grid(const std::vector<StrategyArm>& arms, const std::vector<double>& losses,
                                 double flow_veh_h);

/// @return `base` for the point: its arm and flow (trial_setup) and channel faults dropping `loss` of every topic.
sim::MergeTrialSetup loss_setup(const sim::MergeTrialSetup& base, const LossPoint& point);

/// One lossy trial: its outcome, and what loss does to the negotiation.
struct LossOutcome {
  TrialOutcome outcome;
  std::uint32_t requests = 0;
  std::uint32_t acquiesced = 0;    ///< windows that passed in silence taken as acquiescence (MergeStats::acquiesced)
  std::uint32_t violations = 0;    ///< right-of-way violations the referee saw
  std::uint32_t resent = 0;        ///< requests sent again, not yet echoed (MergeStats::requests_resent)
  std::uint32_t echo_answers = 0;  ///< sessions ended by f2's echoed answer (MergeStats::echo_answers)
  std::uint32_t unanswered = 0;    ///< windows a negotiating f2 never echoed (MergeStats::unanswered)
};

struct LossResults {
  std::vector<LossPoint> points;
  std::size_t trials = 0;
  std::vector<LossOutcome> outcomes;  ///< outcomes[point * trials + trial]
};

/// @brief Runs `trials` Section 5 merge trials of every loss point (keyed as the Fig 9 point of its arm and flow).
LossResults run_loss(const sim::MergeTrialSetup& base, const std::vector<LossPoint>& points, std::size_t trials,
                     RunnerOptions options);

/// One row of loss.csv: strategy,loss,trials,completed_share,collisions,mean_time_s,requests,acquiesced,violations,
/// resent,echo_answers,unanswered (the counts summed over the point's trials)
/// (mean_time_s over all trials, a trial not completed counted at the cap, as in fig9.csv).
struct LossRow {
  std::string strategy;  ///< "rss" or "new"
  double loss = 0.0;
  std::size_t trials = 0;
  double completed_share = 0.0;
  std::size_t collisions = 0;
  double mean_time_s = 0.0;
  std::size_t requests = 0;      ///< requests sent, over all trials (a request sent again counts once)
  std::size_t acquiesced = 0;    ///< of them, ended in silence taken as acquiescence
  std::size_t violations = 0;    ///< right-of-way violations, over all trials
  std::size_t resent = 0;        ///< requests sent again because f2's state had not echoed them
  std::size_t echo_answers = 0;  ///< sessions ended by an answer taken from f2's echo
  std::size_t unanswered = 0;    ///< windows that ended with a negotiating f2 never echoing the request
};
inline constexpr const char* loss_header =
    "strategy,loss,trials,completed_share,collisions,mean_time_s,requests,acquiesced,violations,resent,echo_answers,"
    "unanswered";

std::vector<LossRow> loss_rows(const LossResults& results);
std::string to_csv(const std::vector<LossRow>& rows);
std::variant<std::vector<LossRow>, std::string> parse_loss_csv(const std::string& text);
/// @return the rows as a fixed-width text table (for the terminal), with requests, acquiesced and violations.
std::string loss_text(const std::vector<LossRow>& rows);

}  // namespace row::experiment
