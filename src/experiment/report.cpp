#include "row/experiment/report.hpp"

#include "report_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace row::experiment {
namespace {

using text::fmt;

std::string strategy_name(const StrategyArm& a) { return a.strategy == StrategyKind::rss ? "rss" : "new"; }

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, sep)) out.push_back(field);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}

bool to_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

// Parses `text` line by line: header check, then `row(fields)` fills one row or returns false.
template <class Row, class Fill>
std::variant<std::vector<Row>, std::string> parse_csv(const std::string& text, const char* header, std::size_t columns,
                                                      Fill fill) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != header) return std::string("line 1: the header is not ") + header;
  std::vector<Row> rows;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const auto fields = split(line, ',');
    Row r;
    if (fields.size() != columns || (fields[0] != "rss" && fields[0] != "new") || !fill(fields, r)) {
      return "line " + std::to_string(number) + ": not a row of " + header;
    }
    r.strategy = fields[0];
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

std::vector<Fig9Row> fig9_rows(const LaneChangeResults& results, const std::vector<StrategyArm>& arms,
                               const std::vector<double>& flows) {
  std::vector<Fig9Row> out;
  for (const auto& a : arms) {
    for (const double f : flows) {
      const std::size_t i = results.find(a, f);
      if (i == results.points.size()) continue;
      const TimeSummary s = summarize_time(results.of(i));
      out.push_back({strategy_name(a), a.strategy == StrategyKind::rss ? 0.0 : a.consent_probability, f, s.trials,
                     s.mean_s, s.ci95_s, s.capped_share});
    }
  }
  return out;
}

std::vector<Fig10Row> fig10_rows(const LaneChangeResults& results, const std::vector<StrategyArm>& arms,
                                 const std::vector<double>& flows, const std::vector<double>& budgets_s) {
  std::vector<Fig10Row> out;
  for (const auto& a : arms) {
    for (const double f : flows) {
      const std::size_t i = results.find(a, f);
      if (i == results.points.size()) continue;
      const auto trials = results.of(i);
      for (const double b : budgets_s) {
        out.push_back({strategy_name(a), a.strategy == StrategyKind::rss ? 0.0 : a.consent_probability, f, b,
                       trials.size(), success_rate(trials, b)});
      }
    }
  }
  return out;
}

std::string to_csv(const std::vector<Fig9Row>& rows) {
  std::ostringstream os;
  os << fig9_header << '\n';
  for (const auto& r : rows) {
    os << r.strategy << ',' << fmt(-1, r.consent_probability) << ',' << fmt(-1, r.flow_veh_h) << ',' << r.trials << ','
       << fmt(3, r.mean_time_s) << ',' << fmt(3, r.ci95_s) << ',' << fmt(4, r.capped_share) << '\n';
  }
  return os.str();
}

std::string to_csv(const std::vector<Fig10Row>& rows) {
  std::ostringstream os;
  os << fig10_header << '\n';
  for (const auto& r : rows) {
    os << r.strategy << ',' << fmt(-1, r.consent_probability) << ',' << fmt(-1, r.flow_veh_h) << ','
       << fmt(-1, r.budget_s) << ',' << r.trials << ',' << fmt(4, r.success_rate) << '\n';
  }
  return os.str();
}

std::variant<std::vector<Fig9Row>, std::string> parse_fig9_csv(const std::string& text) {
  return parse_csv<Fig9Row>(text, fig9_header, 7, [](const std::vector<std::string>& f, Fig9Row& r) {
    double trials = 0.0;
    const bool ok = to_number(f[1], r.consent_probability) && to_number(f[2], r.flow_veh_h) &&
                    to_number(f[3], trials) && to_number(f[4], r.mean_time_s) && to_number(f[5], r.ci95_s) &&
                    to_number(f[6], r.capped_share) && trials >= 0.0;
    r.trials = static_cast<std::size_t>(trials);
    return ok;
  });
}

std::variant<std::vector<Fig10Row>, std::string> parse_fig10_csv(const std::string& text) {
  return parse_csv<Fig10Row>(text, fig10_header, 6, [](const std::vector<std::string>& f, Fig10Row& r) {
    double trials = 0.0;
    const bool ok = to_number(f[1], r.consent_probability) && to_number(f[2], r.flow_veh_h) &&
                    to_number(f[3], r.budget_s) && to_number(f[4], trials) && to_number(f[5], r.success_rate) &&
                    trials >= 0.0;
    r.trials = static_cast<std::size_t>(trials);
    return ok;
  });
}

RssCrossing rss_crossing(const std::vector<Fig9Row>& fig9) {
  RssCrossing c;
  for (const auto& r : fig9) {
    if (r.strategy == "rss") c.rss.push_back(r);
  }
  std::sort(c.rss.begin(), c.rss.end(), [](const Fig9Row& a, const Fig9Row& b) { return a.flow_veh_h < b.flow_veh_h; });
  c.first_above = c.rss.size();
  for (std::size_t i = c.rss.size(); i-- > 0;) {
    if (!(c.rss[i].mean_time_s > c.level_s)) break;
    c.first_above = i;
  }
  if (c.first_above == 0 || c.first_above == c.rss.size()) return c;
  const Fig9Row& a = c.rss[c.first_above - 1];
  const Fig9Row& b = c.rss[c.first_above];
  c.flow_veh_h =
      a.flow_veh_h + (c.level_s - a.mean_time_s) * (b.flow_veh_h - a.flow_veh_h) / (b.mean_time_s - a.mean_time_s);
  return c;
}

// Row 1 of the comparison (Fig 9): RSS above 2 min for flows above about 1160 veh/h.
static void rss_row(std::ostringstream& os, const std::vector<Fig9Row>& fig9) {
  const RssCrossing c = rss_crossing(fig9);
  const auto& rss = c.rss;
  std::string ours = "no RSS rows";
  bool agrees = false;
  if (!rss.empty()) {
    if (c.first_above == rss.size()) {
      ours = "the RSS mean stays at or below 120 s up to " + fmt(-1, rss.back().flow_veh_h) + " veh/h (" +
             fmt(1, rss.back().mean_time_s) + " s there)";
    } else if (c.first_above == 0) {
      ours = "the RSS mean is above 120 s already at " + fmt(-1, rss.front().flow_veh_h) + " veh/h";
    } else {
      const Fig9Row& a = rss[c.first_above - 1];
      const Fig9Row& b = rss[c.first_above];
      ours = "the RSS mean passes 120 s at about " + fmt(0, *c.flow_veh_h) + " veh/h (" + fmt(1, a.mean_time_s) +
             " s at " + fmt(-1, a.flow_veh_h) + ", " + fmt(1, b.mean_time_s) + " s at " + fmt(-1, b.flow_veh_h) +
             " veh/h)";
      agrees = std::abs(*c.flow_veh_h - paper_rss_crossing_veh_h) <= 100.0;
    }
    ours += "; " + fmt(1, rss.back().mean_time_s) + " s at " + fmt(-1, rss.back().flow_veh_h) +
            " veh/h, capped share " + fmt(1, 100.0 * rss.back().capped_share) + " %";
  }
  os << "| RSS: mean time cost above 2 min for flows above about 1160 veh/h (Fig 9) | " << ours << " | "
     << (agrees ? "yes (within 100 veh/h)" : "no") << " |\n";
}

// Row 2 of the comparison (Fig 9): the new strategy within 1 min when at least 25 % consent.
static void new_strategy_time_row(std::ostringstream& os, const std::vector<Fig9Row>& fig9) {
  std::ostringstream ours;
  bool all_under = true;
  bool any = false;
  std::map<double, std::pair<double, double>> worst;  // p -> (mean, flow)
  for (const auto& r : fig9) {
    if (r.strategy != "new" || r.consent_probability < 0.25 - 1e-9) continue;
    any = true;
    auto& w = worst[r.consent_probability];
    if (r.mean_time_s > w.first) w = {r.mean_time_s, r.flow_veh_h};
    all_under = all_under && r.mean_time_s <= 60.0;
  }
  ours << "largest mean over all flows: ";
  bool first = true;
  for (const auto& [p, w] : worst) {
    ours << (first ? "" : ", ") << "p = " << fmt(-1, p) << ": " << fmt(1, w.first) << " s (at " << fmt(-1, w.second)
         << " veh/h)";
    first = false;
  }
  os << "| new strategy: lane change within 1 min when at least 25 % of target-lane vehicles consent (Fig 9) | "
     << (any ? ours.str() : "no rows") << " | " << (any && all_under ? "yes" : "no") << " |\n";
}

// Row 3 of the comparison (Fig 10): the new strategy's success rate above 69 %, read at the largest budget and at
// 60 s.
static void new_strategy_success_row(std::ostringstream& os, const std::vector<Fig10Row>& fig10) {
  std::vector<double> flows, budgets;
  for (const auto& r : fig10) {
    if (std::find(flows.begin(), flows.end(), r.flow_veh_h) == flows.end()) flows.push_back(r.flow_veh_h);
    if (std::find(budgets.begin(), budgets.end(), r.budget_s) == budgets.end()) budgets.push_back(r.budget_s);
  }
  std::sort(budgets.begin(), budgets.end());
  std::ostringstream ours;
  bool agrees = !fig10.empty();
  for (const double f : flows) {
    for (const double b : {budgets.empty() ? 0.0 : budgets.back(), 60.0}) {
      double lowest = 2.0, at_p = 0.0, rss = -1.0;
      for (const auto& r : fig10) {
        if (r.flow_veh_h != f || r.budget_s != b) continue;
        if (r.strategy == "rss") {
          rss = r.success_rate;
        } else if (r.success_rate < lowest) {
          lowest = r.success_rate;
          at_p = r.consent_probability;
        }
      }
      if (lowest > 1.0) continue;
      if (b == budgets.back()) agrees = agrees && lowest > 0.69;
      ours << fmt(-1, f) << " veh/h, " << fmt(-1, b) << " s: lowest new " << fmt(1, 100.0 * lowest)
           << " % (p = " << fmt(-1, at_p) << ")";
      if (rss >= 0.0) ours << ", RSS " << fmt(1, 100.0 * rss) << " %";
      ours << "; ";
    }
  }
  std::string text = ours.str();
  if (text.size() >= 2) text.resize(text.size() - 2);
  os << "| new strategy: success rate stable above 69 % (Fig 10) | " << (text.empty() ? "no rows" : text) << " | "
     << (agrees ? "yes (at the largest budget)" : "no") << " |\n";
}

// Rows 1-3 of the comparison: the claims of Section 5 (Fig 9, Fig 10).
static void section5_rows(std::ostringstream& os, const std::vector<Fig9Row>& fig9,
                          const std::vector<Fig10Row>& fig10) {
  rss_row(os, fig9);
  new_strategy_time_row(os, fig9);
  new_strategy_success_row(os, fig10);
}

std::string comparison_markdown(const std::vector<Fig9Row>& fig9, const std::vector<Fig10Row>& fig10,
                                const std::vector<Table2Row>& table2) {
  std::ostringstream os;
  const std::size_t trials = fig9.empty() ? (fig10.empty() ? 0 : fig10.front().trials) : fig9.front().trials;
  const std::size_t trials2 = table2.empty() ? 0 : table2.front().trials;
  const bool section5 = !fig9.empty() || !fig10.empty() || table2.empty();
  os << "| paper (Section 5 / 6.3) | this project ("
     << (section5 ? std::to_string(trials) + " trials per point" : std::string())
     << (table2.empty()
             ? std::string()
             : (section5 ? "; " : "") + std::string("Table 2: ") + std::to_string(trials2) + " trials a point")
     << ") | agrees |\n"
     << "|---|---|---|\n";
  if (section5) section5_rows(os, fig9, fig10);

  // 4. Table 2 (Section 6.3): the shares of the three states, ours beside the paper's.
  for (const auto& cell : paper_table2()) {
    const std::string title = fmt(-1, cell.flow_veh_h) + " veh/h, " +
                              (std::string(cell.strategy) == "rss" ? "RSS" : "new") + ": State 1 " +
                              fmt(-1, cell.state1_pct) + " %, State 2 " + fmt(-1, cell.state2_pct) + " %, State 3 " +
                              fmt(-1, cell.state3_pct) + " %";
    const auto it = std::find_if(table2.begin(), table2.end(), [&](const Table2Row& r) {
      return r.strategy == cell.strategy && r.flow_veh_h == cell.flow_veh_h;
    });
    if (it == table2.end()) {
      os << "| Table 2, " << title << " | not run (`row experiment table2`) | - |\n";
      continue;
    }
    const double s1 = 100.0 * it->state1_share, s2 = 100.0 * it->state2_share, s3 = 100.0 * it->state3_share;
    const std::size_t merged = it->trials - it->no_merge;
    const bool agrees = std::abs(s1 - cell.state1_pct) <= 5.0 && std::abs(s2 - cell.state2_pct) <= 5.0 &&
                        std::abs(s3 - cell.state3_pct) <= 0.1 && merged > 0;
    os << "| Table 2, " << title << " | State 1 " << fmt(2, s1) << " %, State 2 " << fmt(2, s2) << " %, State 3 "
       << fmt(2, s3) << " % (of " << merged << " trials that merged; " << it->no_merge << " of " << it->trials
       << " never started a move) | " << (agrees ? "yes (within 5 points)" : "no") << " |\n";
  }
  return os.str();
}

std::string to_csv(const std::vector<Table2Row>& rows) {
  std::ostringstream os;
  os << table2_header << '\n';
  for (const auto& r : rows) {
    os << r.strategy << ',' << fmt(-1, r.flow_veh_h) << ',' << r.trials << ',' << fmt(4, r.state1_share) << ','
       << fmt(4, r.state2_share) << ',' << fmt(4, r.state3_share) << ',' << r.no_merge << '\n';
  }
  return os.str();
}

std::variant<std::vector<Table2Row>, std::string> parse_table2_csv(const std::string& text) {
  return parse_csv<Table2Row>(text, table2_header, 7, [](const std::vector<std::string>& f, Table2Row& r) {
    double trials = 0.0, no_merge = 0.0;
    const bool ok = to_number(f[1], r.flow_veh_h) && to_number(f[2], trials) && to_number(f[3], r.state1_share) &&
                    to_number(f[4], r.state2_share) && to_number(f[5], r.state3_share) && to_number(f[6], no_merge) &&
                    trials >= 0.0 && no_merge >= 0.0 && no_merge <= trials;
    r.trials = static_cast<std::size_t>(trials);
    r.no_merge = static_cast<std::size_t>(no_merge);
    return ok;
  });
}

std::string table2_text(const std::vector<Table2Row>& rows) {
  std::ostringstream os;
  char line[200];
  std::snprintf(line, sizeof line, "%-10s %-8s %7s %8s | %-23s | %-23s | %-21s\n", "flow", "strategy", "trials",
                "no_merge", "State 1 % ours / paper", "State 2 % ours / paper", "State 3 % ours / paper");
  os << line;
  for (const auto& r : rows) {
    const PaperTable2Cell* paper = nullptr;
    for (const auto& c : paper_table2()) {
      if (r.strategy == c.strategy && r.flow_veh_h == c.flow_veh_h) paper = &c;
    }
    auto cell = [&](double ours, double theirs) {
      char b[40];
      if (paper) {
        std::snprintf(b, sizeof b, "%7.2f / %6.2f", 100.0 * ours, theirs);
      } else {
        std::snprintf(b, sizeof b, "%7.2f /      -", 100.0 * ours);
      }
      return std::string(b);
    };
    std::snprintf(line, sizeof line, "%-10s %-8s %7zu %8zu | %-23s | %-23s | %-21s\n",
                  (fmt(-1, r.flow_veh_h) + " veh/h").c_str(), r.strategy.c_str(), r.trials, r.no_merge,
                  cell(r.state1_share, paper ? paper->state1_pct : 0).c_str(),
                  cell(r.state2_share, paper ? paper->state2_pct : 0).c_str(),
                  cell(r.state3_share, paper ? paper->state3_pct : 0).c_str());
    os << line;
  }
  return os.str();
}

std::string to_csv(const std::vector<LossRow>& rows) {
  std::ostringstream os;
  os << loss_header << '\n';
  for (const auto& r : rows) {
    os << r.strategy << ',' << fmt(-1, r.loss) << ',' << r.trials << ',' << fmt(4, r.completed_share) << ','
       << r.collisions << ',' << fmt(3, r.mean_time_s) << ',' << r.requests << ',' << r.acquiesced << ','
       << r.violations << ',' << r.resent << ',' << r.echo_answers << ',' << r.unanswered << '\n';
  }
  return os.str();
}

std::variant<std::vector<LossRow>, std::string> parse_loss_csv(const std::string& text) {
  return parse_csv<LossRow>(text, loss_header, 12, [](const std::vector<std::string>& f, LossRow& r) {
    double n[8] = {};  // trials, collisions, then the six counts
    const std::size_t at[8] = {2, 4, 6, 7, 8, 9, 10, 11};
    bool ok = to_number(f[1], r.loss) && to_number(f[3], r.completed_share) && to_number(f[5], r.mean_time_s);
    for (int i = 0; i < 8; ++i) ok = ok && to_number(f[at[i]], n[i]) && n[i] >= 0.0;
    std::size_t* counts[8] = {&r.trials,     &r.collisions, &r.requests,     &r.acquiesced,
                              &r.violations, &r.resent,     &r.echo_answers, &r.unanswered};
    for (int i = 0; i < 8; ++i) *counts[i] = static_cast<std::size_t>(n[i]);
    return ok;
  });
}

std::string loss_text(const std::vector<LossRow>& rows) {
  std::ostringstream os;
  char line[240];
  std::snprintf(line, sizeof line, "%-8s %6s %7s %11s %10s %12s %9s %11s %11s %7s %7s %11s\n", "strategy", "loss",
                "trials", "completed %", "collisions", "mean time s", "requests", "acquiesced", "violations", "resent",
                "echoed", "unanswered");
  os << line;
  for (const auto& r : rows) {
    std::snprintf(line, sizeof line, "%-8s %5.0f%% %7zu %11.2f %10zu %12.1f %9zu %11zu %11zu %7zu %7zu %11zu\n",
                  r.strategy.c_str(), 100.0 * r.loss, r.trials, 100.0 * r.completed_share, r.collisions, r.mean_time_s,
                  r.requests, r.acquiesced, r.violations, r.resent, r.echo_answers, r.unanswered);
    os << line;
  }
  return os.str();
}

}  // namespace row::experiment
