// The figures' gnuplot scripts: Fig 9 draws the paper's anchor and this run's RSS crossing (only when there is one),
// Fig 10 the paper's 69 % line, Table 2 this run's cells beside the paper's (the paper's alone for a cell not run);
// and the RSS crossing itself, interpolated exactly, at its edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "row/experiment/plots.hpp"
#include "row/experiment/report.hpp"

namespace row::experiment {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const std::vector<Fig9Row> crossing_rows{{"rss", 0, 1000, 10, 80, 1, 0},
                                         {"rss", 0, 1100, 10, 100, 1, 0},
                                         {"rss", 0, 1200, 10, 140, 1, 0},
                                         {"new", 0.25, 1200, 10, 50, 1, 0}};

TEST(RssCrossing, InterpolatesBetweenTheLastFlowBelowAndTheFirstAbove) {
  const RssCrossing c = rss_crossing(crossing_rows);
  ASSERT_EQ(c.rss.size(), 3U);
  EXPECT_EQ(c.first_above, 2U);
  ASSERT_TRUE(c.flow_veh_h.has_value());
  EXPECT_DOUBLE_EQ(*c.flow_veh_h, 1150.0);  // 100 s at 1100, 140 s at 1200: 120 s at 1150
}

TEST(RssCrossing, ForGoodOnlyAndNoneAtTheEdges) {
  // Above 120 s at 900, back below at 1000, above from 1100: the crossing for good is between 1000 and 1100.
  const std::vector<Fig9Row> dip{
      {"rss", 0, 900, 1, 130, 0, 0}, {"rss", 0, 1000, 1, 110, 0, 0}, {"rss", 0, 1100, 1, 130, 0, 0}};
  ASSERT_TRUE(rss_crossing(dip).flow_veh_h.has_value());
  EXPECT_DOUBLE_EQ(*rss_crossing(dip).flow_veh_h, 1050.0);
  // Exactly 120 s is not above it.
  const std::vector<Fig9Row> at{{"rss", 0, 1000, 1, 120, 0, 0}, {"rss", 0, 1100, 1, 120, 0, 0}};
  EXPECT_EQ(rss_crossing(at).first_above, 2U);
  EXPECT_FALSE(rss_crossing(at).flow_veh_h.has_value());
  const std::vector<Fig9Row> above{{"rss", 0, 1000, 1, 121, 0, 0}, {"rss", 0, 1100, 1, 130, 0, 0}};
  EXPECT_EQ(rss_crossing(above).first_above, 0U);
  EXPECT_FALSE(rss_crossing(above).flow_veh_h.has_value());
  EXPECT_FALSE(rss_crossing({}).flow_veh_h.has_value());
  // Rows out of order are sorted by flow first.
  std::vector<Fig9Row> shuffled = crossing_rows;
  std::reverse(shuffled.begin(), shuffled.end());
  EXPECT_DOUBLE_EQ(*rss_crossing(shuffled).flow_veh_h, 1150.0);
}

TEST(Fig9Plot, DrawsThePapersAnchorAndThisRunsCrossing) {
  const std::string gp = fig9_plot_script(crossing_rows, "/tmp/x/fig9.png");
  EXPECT_NE(gp.find("set arrow 1 from first 1160.0, graph 0 to first 1160.0, graph 1"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'paper: RSS passes 2 min at 1160 veh/h'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set arrow 2 from first 1150.0, graph 0 to first 1150.0, graph 1"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'this run: RSS passes 2 min at 1150 veh/h'"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set output '/tmp/x/fig9.png'"), std::string::npos);
  EXPECT_EQ(count(gp, "EOD\n"), 2U * 2U);  // two arms, each a block opened and closed
  // No crossing: the paper's line alone.
  const std::vector<Fig9Row> low{{"rss", 0, 1000, 1, 80, 0, 0}, {"rss", 0, 1100, 1, 90, 0, 0}};
  const std::string none = fig9_plot_script(low, "f.png");
  EXPECT_NE(none.find("set arrow 1 "), std::string::npos);
  EXPECT_EQ(none.find("set arrow 2 "), std::string::npos);
  EXPECT_EQ(none.find("this run"), std::string::npos);
}

TEST(Fig10Plot, DrawsThePapers69PercentLine) {
  const std::vector<Fig10Row> rows{{"new", 0.5, 600, 60, 10, 0.8}, {"rss", 0, 600, 60, 10, 0.4}};
  const std::string gp = fig10_plot_script(rows, "f.png");
  EXPECT_NE(gp.find("first 69 to graph 1, first 69 nohead"), std::string::npos) << gp;
  EXPECT_NE(gp.find("paper: new strategy above 69 %"), std::string::npos);
}

TEST(Table2Plot, EachCellOursBesideThePapers) {
  const std::vector<Table2Row> rows{{"new", 600, 100, 0.9, 0.1, 0.0, 2}, {"rss", 1200, 100, 0.5, 0.49, 0.01, 40}};
  const std::string gp = table2_plot_script(rows, "/tmp/t2.png");
  // Two cells run: ours then the paper's; two cells not run: the paper's alone; a gap after each cell.
  EXPECT_EQ(count(gp, "\nours "), 2U) << gp;
  EXPECT_EQ(count(gp, "\npaper "), 4U) << gp;
  EXPECT_EQ(count(gp, "\n\"\" 0 0 0 "), 4U) << gp;
  EXPECT_NE(gp.find("\nours 90.00 10.00 0.00 0\npaper 92.28 7.72 0.00 1\n\"\" 0 0 0 2\n"), std::string::npos) << gp;
  EXPECT_NE(gp.find("\nours 50.00 49.00 1.00 7\npaper 54.32 45.62 0.06 8\n"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set label 'new strategy, 600 veh/h' at first 0.5, graph -0.08 center"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set label 'RSS, 600 veh/h' at first 3.0, graph -0.08 center"), std::string::npos) << gp;
  EXPECT_NE(gp.find("(100 trials a cell"), std::string::npos);
  EXPECT_NE(gp.find("set output '/tmp/t2.png'"), std::string::npos);
}

TEST(Comparison, Table2StateThreeAgreesWithinATenthOfAPoint) {
  // The paper's new strategy at 1200 veh/h: 73.38 / 26.58 / 0.04 %. Ours with State 3 at s3 %: 0.13 agrees, 0.15
  // does not (State 1 and 2 within a tenth of a point either way).
  const auto md = [](double s3) {
    const double s1 = 0.7338, s3_share = s3 / 100.0;
    return comparison_markdown({}, {}, {{"new", 1200, 10000, s1, 1.0 - s1 - s3_share, s3_share, 0}});
  };
  EXPECT_NE(md(0.13).find("State 3 0.13 % (of 10000 trials that merged; 0 of 10000 never started a move) | yes"),
            std::string::npos)
      << md(0.13);
  EXPECT_NE(md(0.15).find("State 3 0.15 % (of 10000 trials that merged; 0 of 10000 never started a move) | no"),
            std::string::npos)
      << md(0.15);
}

}  // namespace
}  // namespace row::experiment
