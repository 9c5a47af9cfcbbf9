#pragma once
/// @file
/// @brief What the experiments write: the CSV files of Fig 9 and Fig 10 (and their parsers, so that plots and the
/// comparison with the paper can be made again from the files), the gnuplot scripts, and the side-by-side table of
/// the paper's claims and this project's numbers. Pure: text in, text out; the caller writes files, runs gnuplot.

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "row/experiment/failure.hpp"
#include "row/experiment/lane_change.hpp"

namespace row::experiment {

/// One row of fig9.csv: strategy,consent_probability,flow_veh_h,trials,mean_time_s,ci95_s,capped_share
struct Fig9Row {
  std::string strategy;  ///< "rss" or "new"
  double consent_probability = 0.0;
  double flow_veh_h = 0.0;
  std::size_t trials = 0;
  double mean_time_s = 0.0;
  double ci95_s = 0.0;
  double capped_share = 0.0;
};

/// One row of fig10.csv: strategy,consent_probability,flow_veh_h,budget_s,trials,success_rate
struct Fig10Row {
  std::string strategy;
  double consent_probability = 0.0;
  double flow_veh_h = 0.0;
  double budget_s = 0.0;
  std::size_t trials = 0;
  double success_rate = 0.0;
};

inline constexpr const char* fig9_header =
    "strategy,consent_probability,flow_veh_h,trials,mean_time_s,ci95_s,capped_share";
inline constexpr const char* fig10_header = "strategy,consent_probability,flow_veh_h,budget_s,trials,success_rate";

/// @return the Fig 9 rows of `results`: every arm (outer) at every flow. Points missing from `results` are skipped.
std::vector<Fig9Row> fig9_rows(const LaneChangeResults& results, const std::vector<StrategyArm>& arms,
                               const std::vector<double>& flows);
/// @return the Fig 10 rows: every arm, flow and budget (outer to inner).
std::vector<Fig10Row> fig10_rows(const LaneChangeResults& results, const std::vector<StrategyArm>& arms,
                                 const std::vector<double>& flows, const std::vector<double>& budgets_s);

/// @return the CSV text (header line, one line per row, '\n' line ends; fixed decimals, so files compare bytewise).
std::string to_csv(const std::vector<Fig9Row>& rows);
std::string to_csv(const std::vector<Fig10Row>& rows);

/// @return the rows of a CSV text, or a message naming the first bad line.
std::variant<std::vector<Fig9Row>, std::string> parse_fig9_csv(const std::string& text);
std::variant<std::vector<Fig10Row>, std::string> parse_fig10_csv(const std::string& text);

/// Section 5: "When lambda > 1160 veh/h, the time cost [of RSS] of more than 2 minutes becomes unbearable".
inline constexpr double paper_rss_crossing_veh_h = 1160.0;

/// Where the RSS mean time cost of Fig 9 passes a level (2 min) for good.
struct RssCrossing {
  double level_s = 120.0;
  std::vector<Fig9Row> rss;  ///< the RSS rows, by flow
  /// The first row from which every mean is above the level; rss.size() when the last is not, 0 when all are.
  std::size_t first_above = 0;
  /// The flow where the mean passes the level, linear between rss[first_above - 1] and rss[first_above];
  /// std::nullopt when first_above is 0 or rss.size().
  std::optional<double> flow_veh_h;
};
/// @return the crossing of the RSS rows of `fig9` at 120 s.
RssCrossing rss_crossing(const std::vector<Fig9Row>& fig9);

/// @brief The paper's claims of Section 5 and Table 2 beside this project's numbers, as a Markdown table.
/// Table 2's rows say "not run" when `table2` has no row for them. A Table 2 cell agrees when State 1 and State 2
/// are within 5 percentage points of the paper's and State 3 within 0.1 points.
std::string comparison_markdown(const std::vector<Fig9Row>& fig9, const std::vector<Fig10Row>& fig10,
                                const std::vector<Table2Row>& table2 = {});

}  // namespace row::experiment
