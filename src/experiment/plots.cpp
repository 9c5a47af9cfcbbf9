#include "row/experiment/plots.hpp"

#include <algorithm>
#include <sstream>

#include "report_text.hpp"

namespace row::experiment {
namespace {

using text::arm_colour;
using text::by_arm;
using text::fmt;
using text::quoted;
using text::terminal;

/// Fig 9's vertical lines, each with its label written along it: the paper's RSS crossing of 2 min, and this
/// run's when it has one.
std::string anchors(const std::vector<Fig9Row>& rows) {
  std::ostringstream os;
  const auto line = [&](int n, double x, const char* dash, const char* colour, const std::string& text) {
    os << "set arrow " << n << " from first " << fmt(1, x) << ", graph 0 to first " << fmt(1, x)
       << ", graph 1 nohead dt " << dash << " lw 2 lc rgb '" << colour << "' front\n"
       << "set label " << n + 3 << " " << quoted(text) << " at first " << fmt(1, x)
       << ", graph 0.5 center rotate by 90 offset -1,0 front tc rgb '" << colour << "'\n";
  };
  line(1, paper_rss_crossing_veh_h, "2", "#444444",
       "paper: RSS passes 2 min at " + fmt(-1, paper_rss_crossing_veh_h) + " veh/h");
  const RssCrossing c = rss_crossing(rows);
  if (c.flow_veh_h)
    line(2, *c.flow_veh_h, "3", "#000000", "this run: RSS passes 2 min at " + fmt(0, *c.flow_veh_h) + " veh/h");
  return os.str();
}

}  // namespace

std::string fig9_plot_script(const std::vector<Fig9Row>& rows, const std::string& png_path) {
  std::ostringstream os;
  const auto arms = by_arm(rows);
  const std::size_t trials = rows.empty() ? 0 : rows.front().trials;
  os << "# Fig 9 (row experiment fig9): mean time cost of a discretionary lane change against target-lane flow.\n"
     << terminal(1400, 900) << "set output " << quoted(png_path) << "\n"
     << "set title "
     << quoted("Fig 9: mean time cost of a discretionary lane change (" + std::to_string(trials) +
               " trials per point, bars: 95% confidence interval)")
     << "\nset xlabel 'target-lane flow (veh/h)'\nset ylabel 'mean time cost (s)'\n"
     << "set grid\nset key top left box opaque\nset yrange [0:*]\nset xtics 200\n"
     << "set object 1 rect from graph 0, first 0 to graph 1, first 60 behind fc rgb '#e5f5e0' fs solid noborder\n"
     << "set object 2 rect from graph 0, first 60 to graph 1, first 120 behind fc rgb '#fff7bc' fs solid noborder\n"
     << "set object 3 rect from graph 0, first 120 to graph 1, graph 1 behind fc rgb '#fde0dd' fs solid noborder\n"
     << "set rmargin 13\n"
     << "set label 1 'under 1 min' at graph 1.01, first 30 left front\n"
     << "set label 2 '1-2 min' at graph 1.01, first 90 left front\n"
     << "set label 3 'over 2 min' at graph 1.01, first 150 left front\n"
     << anchors(rows);
  for (std::size_t i = 0; i < arms.size(); ++i) {
    os << "$arm" << i << " << EOD\n";
    for (const auto& r : arms[i].second) {
      os << fmt(-1, r.flow_veh_h) << ' ' << fmt(3, r.mean_time_s) << ' ' << fmt(3, r.ci95_s) << '\n';
    }
    os << "EOD\n";
  }
  os << "plot ";
  for (std::size_t i = 0; i < arms.size(); ++i) {
    if (i > 0) os << ", \\\n     ";
    os << "$arm" << i << " using 1:2:3 with yerrorlines lw 2 pt 7 ps 0.8 lc rgb '" << arm_colour(i) << "' title "
       << quoted(arms[i].first);
  }
  os << "\n";
  return os.str();
}

std::string fig10_plot_script(const std::vector<Fig10Row>& rows, const std::string& png_path) {
  std::ostringstream os;
  std::vector<double> flows;
  for (const auto& r : rows) {
    if (std::find(flows.begin(), flows.end(), r.flow_veh_h) == flows.end()) flows.push_back(r.flow_veh_h);
  }
  const std::size_t trials = rows.empty() ? 0 : rows.front().trials;
  os << "# Fig 10 (row experiment fig10): share of lane changes completed within a time budget.\n"
     << terminal(static_cast<int>(std::max<std::size_t>(flows.size(), 1) * 800), 850) << "set output "
     << quoted(png_path) << "\n"
     << "set multiplot layout 1," << std::max<std::size_t>(flows.size(), 1) << " title "
     << quoted("Fig 10: success rate of lane changes within a time budget (" + std::to_string(trials) +
               " trials per point)")
     << "\nset xlabel 'time budget (s)'\nset ylabel 'lane changes completed within the budget (%)'\n"
     << "set grid\nset yrange [0:105]\nset key below horizontal maxcols 3 box\n"
     << "set arrow 1 from graph 0, first 69 to graph 1, first 69 nohead dt 2 lw 2 lc rgb '#444444' front\n"
     << "set label 1 'paper: new strategy above 69 %' at graph 0.02, first 66 left front\n";
  for (std::size_t k = 0; k < flows.size(); ++k) {
    std::vector<Fig10Row> panel;
    for (const auto& r : rows) {
      if (r.flow_veh_h == flows[k]) panel.push_back(r);
    }
    const auto arms = by_arm(panel);
    for (std::size_t i = 0; i < arms.size(); ++i) {
      os << "$p" << k << "arm" << i << " << EOD\n";
      for (const auto& r : arms[i].second) {
        os << fmt(-1, r.budget_s) << ' ' << fmt(3, 100.0 * r.success_rate) << '\n';
      }
      os << "EOD\n";
    }
    os << "set title "
       << quoted(std::string(1, static_cast<char>('a' + k)) + ") target-lane flow " + fmt(-1, flows[k]) + " veh/h")
       << "\nplot ";
    for (std::size_t i = 0; i < arms.size(); ++i) {
      if (i > 0) os << ", \\\n     ";
      os << "$p" << k << "arm" << i << " using 1:2 with linespoints lw 2 pt 7 lc rgb '" << arm_colour(i) << "' title "
         << quoted(arms[i].first);
    }
    os << "\n";
  }
  os << "unset multiplot\n";
  return os.str();
}

std::string table2_plot_script(const std::vector<Table2Row>& rows, const std::string& png_path) {
  std::ostringstream os;
  const std::size_t trials = rows.empty() ? 0 : rows.front().trials;
  os << "# Table 2 (row experiment table2): shares of States 1-3, this run beside the paper.\n"
     << terminal(1400, 850) << "set output " << quoted(png_path) << "\n"
     << "set title "
     << quoted("Table 2: negotiation failure, f2 accelerates after acquiescing (" + std::to_string(trials) +
               " trials a cell; shares of the trials that merged)")
     << "\nset ylabel 'share of trials (%)'\nset yrange [0:108]\nset grid ytics\n"
     << "set style data histograms\nset style histogram rowstacked\nset style fill solid 0.85 border -1\n"
     << "set boxwidth 0.7\nset key outside top center horizontal maxrows 1 box\nset xtics nomirror\nset bmargin 5\n";
  std::ostringstream data;
  int x = 0;
  for (const auto& cell : paper_table2()) {
    const std::string name =
        std::string(std::string(cell.strategy) == "rss" ? "RSS, " : "new strategy, ") + fmt(-1, cell.flow_veh_h);
    const auto it = std::find_if(rows.begin(), rows.end(), [&](const Table2Row& r) {
      return r.strategy == cell.strategy && r.flow_veh_h == cell.flow_veh_h;
    });
    const int first = x;
    if (it != rows.end()) {
      data << "ours " << fmt(2, 100.0 * it->state1_share) << ' ' << fmt(2, 100.0 * it->state2_share) << ' '
           << fmt(2, 100.0 * it->state3_share) << ' ' << x++ << '\n';
    }
    data << "paper " << fmt(2, cell.state1_pct) << ' ' << fmt(2, cell.state2_pct) << ' ' << fmt(2, cell.state3_pct)
         << ' ' << x++ << '\n';
    os << "set label " << quoted(name + " veh/h") << " at first " << fmt(1, (first + x - 1) / 2.0)
       << ", graph -0.08 center\n";
    data << "\"\" 0 0 0 " << x++ << '\n';  // a gap between cells
  }
  os << "$t2 << EOD\n"
     << data.str() << "EOD\n"
     << "plot $t2 using 2:xtic(1) title 'State 1: completed' lc rgb '#1b7837', \\\n"
     << "     '' using 3 title 'State 2: returned' lc rgb '#fc8d59', \\\n"
     << "     '' using 4 title 'State 3: collision (its share above each bar)' lc rgb '#d7301f', \\\n"
     << "     '' using 5:($2/2):($2 > 0 ? sprintf('%.1f', $2) : '') with labels notitle, \\\n"
     << "     '' using 5:($2+$3/2):($3 > 0 ? sprintf('%.1f', $3) : '') with labels notitle, \\\n"
     << "     '' using 5:($2+$3+$4+4):($2+$3 > 0 ? sprintf('%.2f', $4) : '') with labels notitle\n";
  return os.str();
}

}  // namespace row::experiment
