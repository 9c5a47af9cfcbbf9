// Scenario files: problems with their line, checks of every field, traffic expansion that repeats for a seed.
#include <gtest/gtest.h>

#include "row/scenario/scenario.hpp"

namespace row::scenario {
namespace {

std::vector<Problem> problems_of(const std::string& text) {
  auto r = parse(text, "s.textproto");
  if (auto* p = std::get_if<std::vector<Problem>>(&r)) return *p;
  return {};
}

Plan plan_of(const std::string& text, const Overrides& o = {}) {
  auto r = parse(text, "s.textproto", o);
  if (auto* p = std::get_if<std::vector<Problem>>(&r)) {
    ADD_FAILURE() << to_string(p->front());
    return {};
  }
  return std::get<Plan>(r);
}

constexpr const char* kTwoCars = R"(schema_version: 1
name: "two"
vehicles { id: "ego" lane: 1 position_m: 0 speed_mps: 20 merging { target_lane: 2 } }
vehicles { id: "f2" lane: 2 position_m: -60 speed_mps: 20 driving { responder: HUMAN consent_probability: 0.5 } }
)";

TEST(Scenario, ASmallScenarioBecomesAPlan) {
  const Plan p = plan_of(kTwoCars);
  ASSERT_EQ(p.vehicles.size(), 2U);
  EXPECT_EQ(p.vehicles[0].setup.role, Role::merging);
  EXPECT_EQ(p.vehicles[0].setup.target_lane, 2);
  EXPECT_EQ(p.vehicles[1].setup.responder, ResponderKind::human);
  EXPECT_DOUBLE_EQ(p.vehicles[1].setup.consent_probability, 0.5);
  EXPECT_EQ(p.vehicles[1].setup.desired_speed_mps, 20.0);
  EXPECT_EQ(p.vendor, "cyclonedds");
  EXPECT_EQ(p.step, std::chrono::milliseconds{100});
  EXPECT_NE(p.vehicles[0].seed, p.vehicles[1].seed);
}

TEST(Scenario, SyntaxErrorsNameTheLineAndColumn) {
  const auto problems = problems_of("schema_version: 1\nname: \"x\"\nvehicles { id: \"a\" lane: one }\n");
  ASSERT_FALSE(problems.empty());
  EXPECT_EQ(problems[0].line, 3);
  EXPECT_GT(problems[0].column, 0);
  EXPECT_EQ(to_string(problems[0]).rfind("s.textproto:3:", 0), 0U) << to_string(problems[0]);
}

TEST(Scenario, UnknownFieldsAreErrorsWithTheirLine) {
  const auto problems = problems_of("schema_version: 1\n\nspeed_limit: 3\n");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0].line, 3);
}

TEST(Scenario, SemanticErrorsNameTheLineOfTheirVehicle) {
  const auto problems = problems_of(R"(schema_version: 1
vehicles { id: "ok" lane: 1 speed_mps: 20 }
vehicles { id: "bad id!" lane: 1 position_m: 100 speed_mps: 20 }
vehicles { id: "fast" lane: 1 position_m: 200 speed_mps: 31 }
vehicles { id: "ok" lane: 7 speed_mps: 20 }
vehicles { id: "jump" lane: 0 speed_mps: 20 merging { target_lane: 2 } }
)");
  ASSERT_EQ(problems.size(), 5U);
  EXPECT_EQ(problems[0].line, 3);  // bad id
  EXPECT_EQ(problems[1].line, 4);  // speed above v_max
  EXPECT_EQ(problems[2].line, 5);  // used twice
  EXPECT_EQ(problems[3].line, 5);  // lane 7
  EXPECT_EQ(problems[4].line, 6);  // target two lanes away
}

TEST(Scenario, ParametersAreValidated) {
  const auto problems = problems_of("schema_version: 1\nparams { a_min_brake_mps2: 7 }\nvehicles { id: \"a\" }\n");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0].line, 2);
  EXPECT_NE(problems[0].message.find("a_min_brake_mps2"), std::string::npos);
}

TEST(Scenario, SchemaVersionAndVendorAreChecked) {
  EXPECT_EQ(problems_of("schema_version: 2\nvehicles { id: \"a\" }\n").at(0).line, 1);
  EXPECT_EQ(problems_of("schema_version: 1\nvendor: \"zenoh\"\nvehicles { id: \"a\" }\n").at(0).line, 2);
  EXPECT_FALSE(problems_of("schema_version: 1\n").empty());  // no vehicles
}

TEST(Scenario, TrafficExpandsTheSameForASeedAndDifferentlyForAnother) {
  const std::string text = std::string(kTwoCars) +
                           "traffic { lane: 2 flow_veh_h: 1200 speed_mps: 20 from_m: -900 to_m: -100 "
                           "driving { responder: PROBABILISTIC consent_probability: 0.25 } }\n";  // behind f2
  const Plan a = plan_of(text);
  const Plan b = plan_of(text);
  Overrides other;
  other.seed = 99;
  const Plan c = plan_of(text, other);
  ASSERT_GT(a.vehicles.size(), 5U);
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
  for (std::size_t i = 0; i < a.vehicles.size(); ++i) {
    EXPECT_EQ(a.vehicles[i].setup.position_m, b.vehicles[i].setup.position_m);
    EXPECT_EQ(a.vehicles[i].seed, b.vehicles[i].seed);
  }
  EXPECT_NE(a.vehicles[3].setup.position_m, c.vehicles[3].setup.position_m);
  EXPECT_EQ(a.vehicles[2].setup.id, "t0");
}

TEST(Scenario, OverridesCapVehiclesAndAlternateVendorsForMixed) {
  Overrides o;
  o.vehicles = 3;
  o.vendor = "mixed";
  o.until_s = 5.0;
  const std::string text =
      std::string(kTwoCars) + "traffic { lane: 2 flow_veh_h: 1200 speed_mps: 20 from_m: -500 to_m: 200 }\n";
  const Plan p = plan_of(text, o);
  ASSERT_EQ(p.vehicles.size(), 3U);
  EXPECT_EQ(p.vehicles[0].vendor, "cyclonedds");
  EXPECT_EQ(p.vehicles[1].vendor, "fastdds");
  EXPECT_EQ(p.vehicles[2].vendor, "cyclonedds");
  EXPECT_EQ(p.until, std::chrono::seconds{5});
}

TEST(Scenario, TheBuiltInDefaultIsTheFig2SceneWithAboutTwentyVehicles) {
  const Plan p = plan_of(default_scenario_text());
  EXPECT_GE(p.vehicles.size(), 15U);
  EXPECT_LE(p.vehicles.size(), 21U);
  EXPECT_EQ(p.vehicles[0].setup.id, "ego");
  EXPECT_EQ(p.vehicles[0].setup.strategy, StrategyKind::new_strategy);
  EXPECT_EQ(p.vendor, "cyclonedds");
}

TEST(Scenario, AMissingFileIsOneProblem) {
  auto r = load("/nonexistent/row.textproto");
  ASSERT_TRUE(std::holds_alternative<std::vector<Problem>>(r));
}

TEST(Scenario, VehicleSeedsDifferPerIndexAndSeed) {
  EXPECT_NE(vehicle_seed(1, 0), vehicle_seed(1, 1));
  EXPECT_NE(vehicle_seed(1, 0), vehicle_seed(2, 0));
  EXPECT_EQ(vehicle_seed(7, 3), vehicle_seed(7, 3));
}

// Vehicles that overlap at the start (same lane, fronts closer than a vehicle length, 5 m by default): the referee
// would call it a collision at 0 s. Exactly one length apart they touch, and that is allowed.
//
//   lane 1:   [a]==>  (front at 0)      [b]==>  (front at 4.9): overlap        [c]==> (front at 9.9): touches b
TEST(Scenario, VehiclesThatOverlapAtTheStartAreRefused) {
  const auto problems = problems_of(R"(schema_version: 1
vehicles { id: "a" lane: 1 position_m: 0 speed_mps: 20 }
vehicles { id: "b" lane: 1 position_m: 4.9 speed_mps: 20 }
vehicles { id: "c" lane: 1 position_m: 9.9 speed_mps: 20 }
vehicles { id: "d" lane: 2 position_m: 0 speed_mps: 20 }
)");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0].line, 3);
  EXPECT_NE(problems[0].message.find("'a' and 'b' overlap in lane 1"), std::string::npos) << problems[0].message;
}

TEST(Scenario, APlacedVehicleInsideGeneratedTrafficIsRefused) {
  const std::string traffic =
      "traffic { lane: 2 flow_veh_h: 1200 speed_mps: 20 from_m: -500 to_m: 200 max_vehicles: 3 }\n";
  const Plan free = plan_of(std::string("schema_version: 1\n") + traffic);
  ASSERT_EQ(free.vehicles.size(), 3U);
  const double at = free.vehicles[1].setup.position_m + 1.0;  // one metre ahead of t1's front
  const std::string text = "schema_version: 1\nvehicles { id: \"x\" lane: 2 position_m: " + std::to_string(at) +
                           " speed_mps: 20 }\n" + traffic;
  const auto problems = problems_of(text);
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_NE(problems[0].message.find("'t1' and 'x' overlap in lane 2"), std::string::npos) << problems[0].message;
  EXPECT_EQ(problems[0].line, 3);  // the traffic block's line
}

TEST(Scenario, EnumValuesTheSchemaDoesNotNameAreRefused) {
  // The text format takes a number for an enum; proto3 keeps an unknown one (and the strategy ran as NEW).
  auto one = [](const std::string& vehicle) {
    return problems_of("schema_version: 1\nvehicles { id: \"a\" lane: 1 speed_mps: 20 " + vehicle + " }\n");
  };
  const auto strategy = one("merging { strategy: 7 target_lane: 2 }");
  ASSERT_EQ(strategy.size(), 1U);
  EXPECT_EQ(strategy[0].line, 2);
  EXPECT_EQ(strategy[0].message, "strategy 7 is not one of NEW, RSS");
  EXPECT_EQ(one("driving { responder: 9 }").at(0).message, "responder 9 is not one of RATIONAL, PROBABILISTIC, HUMAN");
  EXPECT_EQ(one("merging { target_lane: 2 answers { responder: -1 } }").at(0).message.rfind("responder -1", 0), 0U);
  EXPECT_EQ(one("fault { kind: 99 }").at(0).message.rfind("kind 99 is not one of NO_FAULT", 0), 0U);
  EXPECT_EQ(problems_of("schema_version: 1\nclock: 2\nvehicles { id: \"a\" }\n").at(0).line, 2);
  EXPECT_TRUE(one("merging { strategy: 1 target_lane: 2 }").empty());  // 1 is RSS
}

TEST(Scenario, TextsAreBoundedValidUtf8) {
  const std::string vehicle = "vehicles { id: \"a\" lane: 1 speed_mps: 20 }\n";
  auto named = [&](const std::string& name) {
    return problems_of("schema_version: 1\nname: \"" + name + "\"\n" + vehicle);
  };
  EXPECT_TRUE(named(std::string(256, 'n')).empty());
  EXPECT_TRUE(named("Fahrstreifenwechsel \xc3\xbc \xe2\x86\x92").empty());  // u-umlaut, an arrow
  const auto long_name = named(std::string(10 * 1024 * 1024, 'n'));         // 10 MB
  ASSERT_EQ(long_name.size(), 1U);
  EXPECT_EQ(long_name[0].line, 2);
  EXPECT_EQ(long_name[0].message, "name is 10485760 bytes long, more than 256");
  for (const char* bad : {"\xff", "a\xc3", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80"}) {
    const auto p = named(bad);  // a stray byte, a cut sequence, an overlong '/', a surrogate, beyond U+10FFFF
    ASSERT_EQ(p.size(), 1U) << bad;
    EXPECT_EQ(p[0].message, "name is not valid UTF-8");
  }
  const auto id = problems_of("schema_version: 1\nvehicles { id: \"" + std::string(300, 'i') + "\" }\n");
  ASSERT_EQ(id.size(), 1U);  // once, and without quoting the 300 bytes
  EXPECT_EQ(id[0].message, "id is 300 bytes long, more than 256");
}

TEST(Scenario, APathThatIsNotARegularFileIsOneProblem) {
  for (const char* path : {"/", "/dev/null"}) {
    auto r = load(path);
    ASSERT_TRUE(std::holds_alternative<std::vector<Problem>>(r)) << path;
    const auto& problems = std::get<std::vector<Problem>>(r);
    ASSERT_EQ(problems.size(), 1U);
    const std::string suffix = "not a regular file";  // "cannot read the scenario: a directory, not a regular file"
    const std::string& m = problems[0].message;
    EXPECT_TRUE(m.size() >= suffix.size() && m.compare(m.size() - suffix.size(), suffix.size(), suffix) == 0)
        << path << ": " << m;
  }
}

}  // namespace
}  // namespace row::scenario
