#pragma once
/// @file
/// @brief The gnuplot scripts of the experiments' figures (data inline): Fig 9, Fig 10 and Table 2, each with the
/// paper's anchors drawn beside this project's numbers. Pure: rows in, script text out; the caller runs gnuplot.

#include <string>
#include <vector>

#include "row/experiment/failure.hpp"
#include "row/experiment/report.hpp"

namespace row::experiment {

/// @return a script that draws Fig 9 into `png_path`: mean time cost with its 95 % interval against flow, one line
/// per arm, the 1 min and 2 min levels shaded as in the paper, the paper's anchor (RSS passes 2 min at 1160 veh/h)
/// as a dashed vertical line and this run's RSS crossing (rss_crossing) as a dotted one.
std::string fig9_plot_script(const std::vector<Fig9Row>& rows, const std::string& png_path);

/// @return a script that draws Fig 10 into `png_path`: success rate against budget, one panel per flow, the
/// paper's 69 % line.
std::string fig10_plot_script(const std::vector<Fig10Row>& rows, const std::string& png_path);

/// @return a script that draws Table 2 into `png_path`: for each of the paper's four cells (strategy, flow), this
/// run's shares of States 1-3 stacked beside the paper's, each share written on its bar. A cell `rows` lacks is drawn
/// for the paper alone.
std::string table2_plot_script(const std::vector<Table2Row>& rows, const std::string& png_path);

}  // namespace row::experiment
