// The conformance kit in-process: the catalogue, case selection, the JUnit report, and every case against this
// project's own vehicle (a LockstepVehicle in real-time mode on the inproc backend) and against fault agents, with
// the kit and the vehicle sharing one manual clock: no test waits on the wall clock.
//
//   responder scene:  L2   f9 ...... IUT ----N---- . l2      merging scene:  L2   f2 ----N---- . l2
//                     L1                     ego                             L1               IUT
#include <gtest/gtest.h>

#include <condition_variable>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "row/conform/cases.hpp"
#include "row/conform/junit.hpp"
#include "row/conform/scene.hpp"
#include "row/fleet/vehicle_runner.hpp"

namespace row::conform {
namespace {

/// The steady clock a runner's wait bounds count on (a frozen vehicle's stay, the join's bounds).
fleet::RunClock steady_wall() {
  using namespace std::chrono;
  return fleet::RunClock{
      [] { return duration_cast<Time>(steady_clock::now().time_since_epoch()); },
      [](Time at) {
        std::this_thread::sleep_until(steady_clock::time_point(duration_cast<steady_clock::duration>(at)));
      }};
}

/// One clock for several threads: sleep_until blocks until every party is blocked, then time jumps to the earliest
/// wake-up asked for. A party that is done leaves.
class SharedManualClock {
 public:
  explicit SharedManualClock(int parties) : parties_(parties) {}
  Time now() {
    std::lock_guard<std::mutex> l(mutex_);
    return now_;
  }
  void sleep_until(int party, Time t) {
    std::unique_lock<std::mutex> l(mutex_);
    if (t <= now_) return;
    wake_at_[party] = t;
    advance();
    woken_.wait(l, [&] { return now_ >= t; });
    wake_at_.erase(party);
  }
  void leave(int party) {
    std::lock_guard<std::mutex> l(mutex_);
    --parties_;
    wake_at_.erase(party);
    advance();
  }

 private:
  void advance() {  // under the lock
    std::optional<Time> earliest;
    int blocked = 0;
    for (const auto& [party, t] : wake_at_) {
      if (t <= now_) continue;
      ++blocked;
      earliest = earliest ? std::min(*earliest, t) : t;
    }
    if (parties_ > 0 && blocked == parties_ && earliest) {
      now_ = *earliest;
      woken_.notify_all();
    }
  }
  std::mutex mutex_;
  std::condition_variable woken_;
  int parties_;
  Time now_{};
  std::map<int, Time> wake_at_;
};

scenario::Plan scene_plan(const std::string& scene, const VehicleId& peer, FaultSetup fault = {}) {
  auto parsed = scenario::parse(*scene_text(scene, peer, {"inproc", 0}), scene + ".textproto");
  auto* plan = std::get_if<scenario::Plan>(&parsed);
  EXPECT_NE(plan, nullptr) << scenario::to_string(std::get<std::vector<scenario::Problem>>(parsed).front());
  for (auto& v : plan->vehicles) {
    if (v.setup.id == peer) v.setup.fault = fault;
  }
  return *plan;
}

const CaseInfo& info_of(const std::string& name) {
  for (const auto& c : catalogue()) {
    if (c.name == name) return c;
  }
  throw std::out_of_range(name);
}

/// Runs one case against this project's vehicle `peer` (with `fault`) in-process; `iut_only` changes the IUT's own
/// setup in the plan it runs (the kit keeps the scene's). @return the verdict.
Verdict play(const std::string& name, FaultSetup fault = {},
             const std::function<void(VehicleSetup&)>& iut_only = nullptr) {
  const CaseInfo& info = info_of(name);
  const VehicleId peer = info.role == Role::responder ? "iut_f2" : "iut_ego";
  const scenario::Plan plan = scene_plan(info.scene, peer, fault);
  std::size_t index = 0;
  while (plan.vehicles[index].setup.id != peer) ++index;
  scenario::Plan iut_plan = plan;
  if (iut_only) iut_only(iut_plan.vehicles[index].setup);
  auto bus = std::make_shared<transport::InprocBus>();
  transport::BackendConfig kit_config;
  kit_config.participant_name = "row-conform";
  transport::BackendConfig iut_config;
  iut_config.participant_name = peer;
  auto kit_t =
      std::move(std::get<std::unique_ptr<transport::Transport>>(transport::Transport::open("inproc", kit_config, bus)));
  auto iut_t =
      std::move(std::get<std::unique_ptr<transport::Transport>>(transport::Transport::open("inproc", iut_config, bus)));

  SharedManualClock clock(2);
  std::atomic<bool> stop{false};
  std::thread iut([&] {
    fleet::RunnerOptions options;
    options.wait_bound = std::chrono::milliseconds{50};  // a frozen vehicle's wall-clock stay (no clock ticks here)
    fleet::LockstepVehicle runner(iut_plan, index, *iut_t, steady_wall(), options);
    fleet::RunClock c{[&] { return clock.now(); }, [&](Time t) { clock.sleep_until(1, t); }};
    std::string why;
    runner.run_realtime(stop, c, why);
    clock.leave(1);
  });
  Counterpart kit(plan, peer, *kit_t, KitClock{[&] { return clock.now(); }, [&](Time t) { clock.sleep_until(0, t); }});
  Verdict v = run_case(info, kit);
  stop = true;
  clock.leave(0);
  iut.join();
  return v;
}

FaultSetup fault(FaultKind kind) {
  FaultSetup f;
  f.kind = kind;
  return f;
}

TEST(Catalogue, NamesAreUniqueStartWithTheRoleAndHaveAScene) {
  std::set<std::string> names;
  const auto scenes = scene_names();
  for (const auto& c : catalogue()) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name;
    EXPECT_EQ(c.name.rfind(std::string(to_string(c.role)) + ".", 0), 0u) << c.name;
    EXPECT_NE(std::find(scenes.begin(), scenes.end(), c.scene), scenes.end()) << c.name;
    EXPECT_FALSE(c.description.empty());
  }
  EXPECT_GE(catalogue().size(), 16u);
}

TEST(Catalogue, PatternsAreGlobsOrWholeNameRegexes) {
  EXPECT_TRUE(matches("", "merging.waits_for_consent"));
  EXPECT_TRUE(matches("merging.*", "merging.waits_for_consent"));
  EXPECT_FALSE(matches("merging.*", "responder.answers_within_window"));
  EXPECT_TRUE(matches("*.keeps_*", "responder.keeps_publishing_state"));
  EXPECT_TRUE(matches("responder.answers_within_windo?", "responder.answers_within_window"));
  EXPECT_TRUE(matches("(responder|merging)\\.re.*", "merging.reject_is_forbidden"));
  EXPECT_FALSE(matches("merging\\.re", "merging.reject_is_forbidden"));  // a regex must match the whole name
  EXPECT_FALSE(valid_pattern("merging.(unclosed"));
  EXPECT_TRUE(valid_pattern("merging.*"));
}

TEST(Scenes, EveryScenePlacesThePeerWithItsRoleAndTheKitsF2InsideN) {
  for (const auto& name : scene_names()) {
    const auto plan = scene_plan(name, "car7");
    ASSERT_FALSE(plan.vehicles.empty()) << name;
    EXPECT_EQ(plan.clock, scenario::ClockMode::realtime);
    const auto& peer = plan.vehicles.front().setup;
    EXPECT_EQ(peer.id, "car7");
    EXPECT_EQ(peer.role == row::Role::merging ? 1 : 0, name == "responder" ? 0 : 1) << name;
  }
  EXPECT_FALSE(scene_text("nowhere", "car7", {}));
}

TEST(Junit, FailuresAndInconclusiveCasesAreMarkedAndEscaped) {
  Verdict ok = pass("consent");
  ok.case_name = "responder.a";
  Verdict bad = fail("MergeResponse", "decision", "consent", "reject <busy> & \"more\"", from_seconds(4.2));
  bad.case_name = "responder.b";
  Verdict odd = inconclusive("f2 rejected");
  odd.case_name = "responder.c";
  std::ostringstream out;
  write_junit(out, "suite", {ok, bad, odd}, {"responder", "responder", "responder"});
  const std::string xml = out.str();
  EXPECT_NE(xml.find("tests=\"3\" failures=\"1\" errors=\"0\" skipped=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<testcase classname=\"row.conform.responder\" name=\"responder.a\" time=\"0.000\"/>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<failure message=\"FAIL responder.b: MergeResponse.decision at 4.20 s: expected consent, got "
                     "reject &lt;busy&gt; &amp; &quot;more&quot;\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<skipped message=\"f2 rejected\"/>"), std::string::npos) << xml;
}

class AgainstOwnVehicle : public ::testing::TestWithParam<std::string> {};

TEST_P(AgainstOwnVehicle, Passes) {
  const Verdict v = play(GetParam());
  std::cout << v.line() << '\n';
  EXPECT_EQ(v.outcome, Outcome::passed) << v.line();
}

std::vector<std::string> all_names() {
  std::vector<std::string> out;
  for (const auto& c : catalogue()) out.push_back(c.name);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, AgainstOwnVehicle, ::testing::ValuesIn(all_names()), [](const auto& p) {
  std::string n = p.param;
  std::replace(n.begin(), n.end(), '.', '_');
  return n;
});

void expect_failure(const Verdict& v, const std::string& text) {
  std::cout << v.line() << '\n';
  EXPECT_EQ(v.outcome, Outcome::failed) << v.line();
  EXPECT_NE(v.line().find(text), std::string::npos) << v.line();
}

/// The IUT's setup change that makes it a human-like responder consenting with probability `p`.
std::function<void(VehicleSetup&)> human_responder(double p) {
  return [p](VehicleSetup& s) {
    s.responder = ResponderKind::human;
    s.consent_probability = p;
  };
}

TEST(AgainstFaults, LateAnswersMissTheWindow) {
  expect_failure(play("responder.answers_within_window", fault(FaultKind::late_answers)), "MergeResponse.sent_at_ns");
}

TEST(AgainstFaults, ContradictoryAnswersDifferFromTheFirst) {
  expect_failure(play("responder.duplicate_same_answer", fault(FaultKind::contradictory_answers)),
                 "to request 1 the same as the first, consent, got reject");
}

TEST(AgainstFaults, AnImpersonatorAnswersForAnotherVehicle) {
  expect_failure(play("responder.ignores_other_addressee", fault(FaultKind::impersonate)),
                 "expected no answer to request 1, addressed to f9, got consent from iut_f2");
}

TEST(AgainstFaults, AForgingImpersonatorIsCaughtToo) {
  FaultSetup f = fault(FaultKind::impersonate);
  f.forge = true;
  expect_failure(play("responder.ignores_other_addressee", f), "got consent claiming to be from f9");
}

TEST(AgainstFaults, AFrozenResponderStopsItsStateStream) {
  expect_failure(play("responder.keeps_publishing_state", fault(FaultKind::freeze)), "VehicleState.stamp_ns");
}

TEST(AgainstFaults, AResponderThatAcceleratesAfterConsent) {
  expect_failure(play("responder.keeps_out_of_granted_area", fault(FaultKind::accelerate_after_consent)),
                 "VehicleState.accel_mps2");
}

// A human-like responder reads no lanes: its silent consent (p = 1) grants the area to a request for the lane the
// requester is in, which an automated responder must not (docs/protocol.md 3.8); the case sees the grant.
TEST(AgainstFaults, AGrantForAMisfitRequestIsSeenInTheStance) {
  expect_failure(play("responder.refuses_other_lane", {}, human_responder(1.0)), "VehicleState.grant_to");
}

// A responder that answers each request twice, the second time the opposite way, consents to the second requester
// while the first holds the grant.
TEST(AgainstFaults, AContradictoryResponderConsentsWhileBusy) {
  expect_failure(play("responder.busy_while_granted", fault(FaultKind::contradictory_answers)),
                 "no consent to vb's request 1 while ego holds the grant");
}

// A responder whose states stop after it showed the grant cannot show the release.
TEST(AgainstFaults, AFrozenResponderShowsNoRelease) {
  FaultSetup f = fault(FaultKind::freeze);
  f.start_after = std::chrono::milliseconds{800};
  expect_failure(play("responder.releases_on_staleness", f), "grant_to ego in the newest state");
}

// The kit judges a negotiation with the product's requester rules (RequesterSession): a responder that answers by
// accelerating (a human-like responder's silent reject) granted nothing, even though it is silent and its
// acceleration ends with the window: the case cannot judge, and says so.
TEST(AgainstFaults, ASilentRejectByAccelerationGrantsNothing) {
  const Verdict v = play("responder.keeps_out_of_granted_area", {}, human_responder(0.0));
  std::cout << v.line() << '\n';
  EXPECT_EQ(v.outcome, Outcome::inconclusive) << v.line();
  EXPECT_NE(v.line().find("ended rejected"), std::string::npos) << v.line();
}

// An intent shown before the scene's wish would tie with the rival's at `since` 0, and the tie would go by id: the
// kit names that instead, whatever the IUT's id.
TEST(AgainstFaults, AnIntentBeforeTheWishIsNamedNotJudgedByTheTie) {
  expect_failure(play("merging.yields_to_earlier_intent", {}, [](VehicleSetup& s) { s.merge_after = Time{0}; }),
                 "MergeIntent.since");
}

TEST(AgainstFaults, AMergerThatMovesBeforeTheAnswer) {
  expect_failure(play("merging.waits_for_consent", fault(FaultKind::merge_before_answer)),
                 "expected no lateral move before");
}

TEST(AgainstFaults, AMergerThatMovesBeforeTheAnswerIgnoresAReject) {
  expect_failure(play("merging.reject_is_forbidden", fault(FaultKind::merge_before_answer)),
                 "expected no lateral move into f2's negotiable area after f2 rejected request");
}

/// Two transports on one in-process bus: the kit's and the IUT's.
struct KitAndIut {
  std::shared_ptr<transport::InprocBus> bus = std::make_shared<transport::InprocBus>();
  std::unique_ptr<transport::Transport> kit = open("row-conform");
  std::unique_ptr<transport::Transport> iut = open("iut_ego");
  std::unique_ptr<transport::Transport> open(const std::string& name) {
    transport::BackendConfig config;
    config.participant_name = name;
    return std::move(
        std::get<std::unique_ptr<transport::Transport>>(transport::Transport::open("inproc", config, bus)));
  }
};

TEST(Counterpart, AFakesStateIsStampedWithTheTimeItsPositionHolds) {
  const scenario::Plan plan = scene_plan("merging", "iut_ego");
  KitAndIut t;
  Time manual{};
  Counterpart kit(plan, "iut_ego", *t.kit, KitClock{[&] { return manual; }, [&](Time at) { manual = at; }});
  const double x0 = kit.fake(VehicleId(kit_f2)).state.position_m;
  kit.step();  // step 0: from 0 to one step
  const VehicleState& f2 = kit.fake(VehicleId(kit_f2)).state;
  EXPECT_EQ(f2.stamp, plan.step);
  EXPECT_DOUBLE_EQ(f2.position_m, x0 + f2.speed_mps * to_seconds(plan.step));  // it cruises: no acceleration
  kit.step();
  EXPECT_EQ(kit.fake(VehicleId(kit_f2)).state.stamp, 2 * plan.step);
}

TEST(Join, AnIutStartedWithJoinReportsReadyAndStartsOnTheKitsTickZero) {
  const scenario::Plan plan = scene_plan("merging", "iut_ego");
  std::size_t index = 0;
  while (plan.vehicles[index].setup.id != "iut_ego") ++index;
  KitAndIut t;
  std::atomic<bool> stop{false};
  fleet::VehicleExit iut_exit = fleet::VehicleExit::interrupted;
  std::string why;
  std::thread iut([&] {
    fleet::RunnerOptions options;
    options.wait_bound = std::chrono::seconds{30};  // a hang bound: the join ends on tick 0
    fleet::LockstepVehicle runner(plan, index, *t.iut, steady_wall(), options);
    iut_exit = runner.join_realtime(stop, why);
  });
  const auto epoch = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  KitClock clock{[epoch] { return std::chrono::duration_cast<Time>(std::chrono::steady_clock::now() - *epoch); },
                 [epoch](Time at) { std::this_thread::sleep_until(*epoch + at); }};
  Counterpart kit(plan, "iut_ego", *t.kit, clock);
  bool started = false;
  const bool joined = kit.join(std::chrono::seconds{30}, [&] {
    started = true;
    *epoch = std::chrono::steady_clock::now();
  });
  iut.join();
  EXPECT_TRUE(joined);
  EXPECT_TRUE(started);
  EXPECT_EQ(iut_exit, fleet::VehicleExit::ok) << why;  // it heard tick 0
  ASSERT_TRUE(kit.peer_state().has_value());           // its initial state, heard during the join
  EXPECT_EQ(kit.peer_state()->stamp, Time{0});
  EXPECT_LT(clock.now(), std::chrono::seconds{30});  // run time restarted at tick 0
}

TEST(Join, WithoutAReadyReportTheKitGivesUpAtItsBoundAndWritesNoTick) {
  const scenario::Plan plan = scene_plan("merging", "iut_ego");
  KitAndIut t;
  Time manual{};
  KitClock clock{[&] { return manual; }, [&](Time at) { manual = std::max(manual, at); }};
  Counterpart kit(plan, "iut_ego", *t.kit, clock);
  bool started = false;
  EXPECT_FALSE(kit.join(std::chrono::milliseconds{300}, [&] { started = true; }));
  EXPECT_FALSE(started);
  EXPECT_EQ(manual, std::chrono::milliseconds{310});  // the first poll past the bound
  std::vector<transport::Incoming> heard;
  t.iut->drain(Time{0}, heard);
  std::size_t states = 0;
  for (const auto& item : heard) {
    const auto* m = std::get_if<Message>(&item);
    if (!m) continue;
    EXPECT_FALSE(std::holds_alternative<ClockTick>(*m));
    if (const auto* s = std::get_if<VehicleState>(m)) {
      EXPECT_EQ(s->stamp, Time{0});
      ++states;
    }
  }
  EXPECT_EQ(states, 8u);  // f2 and l2, at 0, 100, 200 and 300 ms
}

}  // namespace
}  // namespace row::conform
