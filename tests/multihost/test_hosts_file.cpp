// Hosts files (agents/row/hosts_file.hpp): the split of a scenario's vehicles over hosts, and every problem a file
// can have, with its line.
#include <gtest/gtest.h>

#include <string>

#include "hosts_file.hpp"

namespace row::cli {
namespace {

// Seven vehicles, in this order: the split refers to it.
//
//   lane 2:   t0 ---- t1 ---- t2 ---- t3 ---- t4
//   lane 1:               ego ---------------- l1
const scenario::Plan& plan() {
  static const scenario::Plan p = [] {
    const char* text = R"(schema_version: 1
name: "seven"
vendor: "cyclonedds"
until_s: 10
vehicles { id: "ego" lane: 1 position_m: 0 speed_mps: 20 merging { strategy: NEW target_lane: 2 } }
vehicles { id: "l1" lane: 1 position_m: 150 speed_mps: 20 driving { responder: RATIONAL } }
vehicles { id: "t0" lane: 2 position_m: -200 speed_mps: 20 driving { responder: RATIONAL } }
vehicles { id: "t1" lane: 2 position_m: -100 speed_mps: 20 driving { responder: RATIONAL } }
vehicles { id: "t2" lane: 2 position_m: 0 speed_mps: 20 driving { responder: RATIONAL } }
vehicles { id: "t3" lane: 2 position_m: 100 speed_mps: 20 driving { responder: RATIONAL } }
vehicles { id: "t4" lane: 2 position_m: 200 speed_mps: 20 driving { responder: RATIONAL } }
)";
    auto parsed = scenario::parse(text, "seven.textproto");
    if (auto* problems = std::get_if<std::vector<scenario::Problem>>(&parsed)) {
      for (const auto& q : *problems) ADD_FAILURE() << to_string(q);
      return scenario::Plan{};
    }
    return std::get<scenario::Plan>(parsed);
  }();
  return p;
}

std::vector<HostPart> parts_of(const std::string& text) {
  auto r = parse_hosts(text, "hosts.textproto", plan());
  if (auto* problems = std::get_if<std::vector<scenario::Problem>>(&r)) {
    for (const auto& q : *problems) ADD_FAILURE() << to_string(q);
    return {};
  }
  return std::get<std::vector<HostPart>>(r);
}

std::vector<std::string> problems_of(const std::string& text) {
  auto r = parse_hosts(text, "hosts.textproto", plan());
  std::vector<std::string> out;
  if (auto* problems = std::get_if<std::vector<scenario::Problem>>(&r)) {
    for (const auto& q : *problems) out.push_back(to_string(q));
  }
  return out;
}

using Indices = std::vector<std::size_t>;

TEST(HostsFile, ThreePartsShareSevenVehiclesInContiguousBlocks) {
  const auto parts = parts_of(R"(schema_version: 1
part { name: "a" network: "interface:rowmh-a0" }
part { name: "b" network: "interface:rowmh-b0" }
part { name: "c" network: "interface:rowmh-c0" })");
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0].vehicles, (Indices{0, 1, 2}));  // 7 = 3 + 2 + 2: the first part takes the larger block
  EXPECT_EQ(parts[1].vehicles, (Indices{3, 4}));
  EXPECT_EQ(parts[2].vehicles, (Indices{5, 6}));
  EXPECT_EQ(parts[1].name, "b");
  EXPECT_EQ(parts[2].network, "interface:rowmh-c0");
}

TEST(HostsFile, NamedVehiclesStayWithTheirPartAndTheRestIsShared) {
  const auto parts = parts_of(R"(schema_version: 1
part { }
part { vehicles: "t4" vehicles: "ego" }
part { })");
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[1].vehicles, (Indices{0, 6}));     // in scenario order, whatever the file's order
  EXPECT_EQ(parts[0].vehicles, (Indices{1, 2, 3}));  // l1 t0 t1 | t2 t3
  EXPECT_EQ(parts[2].vehicles, (Indices{4, 5}));
  EXPECT_EQ(parts[0].name, "part 0");
  EXPECT_EQ(parts[0].network, "loopback");
}

TEST(HostsFile, APartMayRunNoVehicle) {
  const auto parts = parts_of(R"(schema_version: 1
part { name: "master-only" vehicles: [] }
part { vehicles: ["ego", "l1", "t0", "t1", "t2", "t3", "t4"] })");
  ASSERT_EQ(parts.size(), 2u);
  // A part that names none shares the rest, and nothing is left over.
  EXPECT_TRUE(parts[0].vehicles.empty());
  EXPECT_EQ(parts[1].vehicles.size(), 7u);
}

TEST(HostsFile, TheSplitIsTheSameEveryTime) {
  const std::string text = "schema_version: 1 part { } part { } part { } part { }";
  const auto first = parts_of(text);
  for (int i = 0; i < 3; ++i) {
    const auto again = parts_of(text);
    ASSERT_EQ(again.size(), first.size());
    for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(again[k].vehicles, first[k].vehicles);
  }
  EXPECT_EQ(first[0].vehicles, (Indices{0, 1}));  // 7 = 2 + 2 + 2 + 1
  EXPECT_EQ(first[3].vehicles, (Indices{6}));
}

TEST(HostsFile, ReportsEveryProblemWithItsLine) {
  const auto problems = problems_of(R"(schema_version: 2
part { vehicles: "ego" vehicles: "nobody" }
part { vehicles: "ego" network: "wifi" })");
  ASSERT_EQ(problems.size(), 5u) << ::testing::PrintToString(problems);
  EXPECT_EQ(problems[0], "hosts.textproto:1: schema_version must be 1");
  EXPECT_EQ(problems[1], "hosts.textproto:2: part 0: the scenario has no vehicle 'nobody'");
  EXPECT_NE(problems[2].find("hosts.textproto:3: --network: 'wifi' is none of"), std::string::npos) << problems[2];
  EXPECT_EQ(problems[3], "hosts.textproto:3: vehicle 'ego' is named by part 0 and part 1");
  EXPECT_NE(problems[4].find("belong to no part"), std::string::npos) << problems[4];
}

TEST(HostsFile, RefusesSyntaxErrorsAndAnEmptyFile) {
  const auto syntax = problems_of("schema_version: 1\npart { name: \"a\" colour: 3 }");
  ASSERT_FALSE(syntax.empty());
  EXPECT_EQ(syntax[0].rfind("hosts.textproto:2:", 0), 0u) << syntax[0];
  const auto empty = problems_of("schema_version: 1");
  ASSERT_EQ(empty.size(), 1u);
  EXPECT_NE(empty[0].find("no part"), std::string::npos);
}

TEST(HostsFile, AnUnreadableFileIsAProblem) {
  auto r = load_hosts("/nonexistent/hosts.textproto", plan());
  ASSERT_TRUE(std::holds_alternative<std::vector<scenario::Problem>>(r));
  EXPECT_EQ(to_string(std::get<std::vector<scenario::Problem>>(r).at(0)),
            "/nonexistent/hosts.textproto: cannot read the hosts file: No such file or directory");
}

}  // namespace
}  // namespace row::cli
