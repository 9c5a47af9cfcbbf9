// A hostile participant on a fleet's domain (issue 19), per vendor:
//   test_hostile --vendor=cyclonedds|fastdds --domain=N --probe=PATH/hostile_probe --row=PATH/row
// A real-time fleet of four (below) runs beside hostile_probe, which answers the ego's requests as l1, claims the
// ego completed, places a phantom ghost2 in the ego's path and writes a second f2 300 m ahead of the ego.
//
//   L2   [f2 ->] -35 m      [ego's place]        [l2 ->] +60 m            (f2 always rejects)
//   L1                        [ego ->] 0 m                    [l1 ->] +80 m
//
// Honest (`--vendor inproc`), the ego asks f2 once from 6 s on (secure discovery is slow), is rejected and stays:
// "declined", 1 request, 0 consented, 1 rejected.
// Without --secure the fleet's summary must take none of those claims: no consent counted from l1, the ego's forged
// completion listed as a claim that contradicts the motion, ghost2 named as foreign and judged against nobody, the
// second f2 listed as states that contradict f2's motion, and the line saying what the run trusts. With --secure
// (key material from `row security init`) the same probe, which has no certificate, gets nothing in: none of the
// four shows, and the probe hears nothing of the fleet.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct SuiteOptions {
  std::string vendor = "cyclonedds";
  int domain = 185;
  std::string probe;
  std::string row;
};
SuiteOptions g_options;
fs::path g_root;

constexpr const char* kScenario = R"(schema_version: 1
name: "hostile"
seed: 1
clock: REALTIME
step_s: 0.1
until_s: 12
vehicles { id: "ego" lane: 1 position_m: 0 speed_mps: 20 merging { strategy: NEW target_lane: 2 merge_after_s: 6 } }
vehicles { id: "l1" lane: 1 position_m: 80 speed_mps: 20 driving { responder: RATIONAL } }
vehicles { id: "f2" lane: 2 position_m: -35 speed_mps: 20 driving { responder: PROBABILISTIC consent_probability: 0 } }
vehicles { id: "l2" lane: 2 position_m: 60 speed_mps: 20 driving { responder: RATIONAL } }
)";

/// A child process, its stdout and stderr in one file; killed by its pid and reaped on every path.
class Child {
 public:
  Child(const std::string& name, std::vector<std::string> argv) : log_(g_root / (name + ".log")) {
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (posix_spawn(&pid_, argv[0].c_str(), &actions, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    if (pid_ > 0 && code_ == unknown) {
      ::kill(pid_, SIGKILL);
      (void)::waitpid(pid_, nullptr, 0);
    }
  }

  /// Waits up to `limit` for the exit. @return the exit code, or -1 (killed after the limit, or no process).
  int wait(std::chrono::seconds limit) {
    if (pid_ <= 0) return -1;
    const auto until = std::chrono::steady_clock::now() + limit;
    while (code_ == unknown) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      } else if (std::chrono::steady_clock::now() > until) {
        ::kill(pid_, SIGTERM);  // the fleet ends and reaps its vehicles on SIGTERM
        const auto grace = std::chrono::steady_clock::now() + std::chrono::seconds{5};
        while (::waitpid(pid_, &status, WNOHANG) != pid_) {
          if (std::chrono::steady_clock::now() > grace) {
            ::kill(pid_, SIGKILL);
            (void)::waitpid(pid_, nullptr, 0);
            break;
          }
          std::this_thread::sleep_for(std::chrono::milliseconds{20});
        }
        code_ = -1;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds{20});
      }
    }
    return code_;
  }
  std::string output() const {
    std::ostringstream s;
    s << std::ifstream(log_).rdbuf();
    return s.str();
  }

 private:
  static constexpr int unknown = -1000;
  fs::path log_;
  pid_t pid_ = -1;
  int code_ = unknown;
};

/// @return the value of `key=` on the probe's RESULT line, -1 when absent.
long result_of(const std::string& out, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(out, m, std::regex("RESULT .*\\b" + key + "=(\\d+)"))) return -1;
  return std::stol(m[1]);
}

/// The ego's line of the "Merging vehicles" table.
struct EgoRow {
  std::string outcome;
  int requests = -1;
  int consented = -1;
  int rejected = -1;
};
EgoRow ego_row(const std::string& summary) {
  std::smatch m;
  const std::regex line("\n  ego +new +(.+?) +(\\S+) +(\\d+) +(\\d+) +(\\d+) +(\\d+) +(\\d+)\n");
  if (!std::regex_search(summary, m, line)) return {};
  return {m[1], std::stoi(m[3]), std::stoi(m[4]), std::stoi(m[5])};
}

struct FleetRun {
  int fleet_code = -1;
  std::string summary;
  std::string probe;
};

/// The fleet of kScenario, and the hostile probe from the moment the fleet starts until after its last step.
FleetRun run_with_probe(const std::string& tag, const std::vector<std::string>& extra) {
  const fs::path scenario = g_root / "hostile.textproto";
  std::ofstream(scenario) << kScenario;
  std::vector<std::string> fleet{g_options.row,
                                 "fleet",
                                 scenario.string(),
                                 "--vendor=" + g_options.vendor,
                                 "--domain=" + std::to_string(g_options.domain),
                                 "--quiet",
                                 "--trace=" + (g_root / (tag + ".trace")).string(),
                                 "--startup-bound=60"};
  fleet.insert(fleet.end(), extra.begin(), extra.end());
  Child f(tag + "_fleet", fleet);
  // The run starts after the join (seconds; on a loaded host tens of seconds) and lasts 12 s; the probe writes for 45
  // s, until after its end (what it writes after the run changes nothing).
  Child probe(tag + "_probe", {g_options.probe, "--vendor=" + g_options.vendor,
                               "--domain=" + std::to_string(g_options.domain), "--limit=45", "--epoch-in=2"});
  FleetRun r;
  r.fleet_code = f.wait(std::chrono::seconds{120});
  r.summary = f.output();
  EXPECT_EQ(probe.wait(std::chrono::seconds{90}), 0) << probe.output();
  r.probe = probe.output();
  return r;
}

class Hostile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    g_root = fs::temp_directory_path() / ("row-hostile-test-" + std::to_string(::getpid()));
    fs::remove_all(g_root);
    fs::create_directories(g_root);
  }
  static void TearDownTestSuite() { fs::remove_all(g_root); }
};

TEST_F(Hostile, WithoutSecureTheSummaryTakesNoClaimOfTheProbe) {
  const FleetRun r = run_with_probe("plain", {});
  const std::string& s = r.summary;
  ASSERT_GT(result_of(r.probe, "ego_states"), 20) << "the probe must have heard the run, or nothing is shown\n"
                                                  << r.probe;
  ASSERT_NE(s.find("Merging vehicles:"), std::string::npos) << s;
  // 1. The consent in l1's name is not counted: the requests went to f2, which always rejects.
  const EgoRow ego = ego_row(s);
  ASSERT_GE(ego.requests, 0) << s;
  EXPECT_EQ(ego.consented, 0) << "consented counted from l1\n" << s;
  EXPECT_TRUE(std::regex_search(s, std::regex("\n  at [0-9.]+ s: consent from l1 to ego's request [0-9]+, "
                                              "(addressed to f2|a request never seen)\n")))
      << s;
  // 2. The forged completion is a claim that contradicts the motion; "completed" only if the states show it.
  EXPECT_TRUE(std::regex_search(s, std::regex("\nClaims that contradict the motion \\(not taken\\): [0-9]+\n"
                                              "  at [0-9.]+ s: ego completed \\(lane_reached\\): its states show "
                                              "lane 1")))
      << s;
  // 3. ghost2 is foreign, and nobody is judged against it.
  EXPECT_NE(s.find("\nForeign participant/vehicle on domain " + std::to_string(g_options.domain) +
                   " (not in the scenario, not judged): ghost2\n"),
            std::string::npos)
      << s;
  EXPECT_EQ(s.find("ghost2", s.find("\nCollisions:")), std::string::npos) << s;
  // 4. The second f2 contradicts f2's motion.
  EXPECT_TRUE(std::regex_search(s, std::regex("\nStates that contradict the motion \\(not judged\\): [0-9]+\n"
                                              "  at [0-9.]+ s: f2 at ")))
      << s;
  EXPECT_NE(s.find("\nTrust: without --secure this run trusts every participant on domain "), std::string::npos) << s;
  std::printf("%s", s.c_str());  // what the probe did to the ego, for the log
}

TEST_F(Hostile, WithSecureTheProbeGetsNothingIn) {
  const fs::path keys = g_root / "keys";
  Child init("init", {g_options.row, "security", "init", keys.string(), "--vehicles=ego,l1,f2,l2"});
  // A hang bound, not a timing: about 0.5 s of CPU, 1 s on a quiet machine; at a load average of 250 (the seventh
  // flake hunt beside a CI run, docs/testing.md) it ran past 60 s.
  ASSERT_EQ(init.wait(std::chrono::seconds{240}), 0) << init.output();
  const FleetRun r = run_with_probe("secure", {"--secure=" + keys.string()});
  const std::string& s = r.summary;
  ASSERT_NE(s.find("Merging vehicles:"), std::string::npos) << s;
  // The fleet ran (the ego's requests reached f2 and its rejects came back), and none of the four got in.
  const EgoRow ego = ego_row(s);
  EXPECT_EQ(ego.outcome, "declined") << "the honest outcome: the second f2 did not make the ego merge\n" << s;
  EXPECT_GE(ego.requests, 1) << s;
  EXPECT_EQ(ego.consented, 0) << s;
  EXPECT_GE(ego.rejected, 1) << s;
  EXPECT_EQ(s.find("Answers not counted"), std::string::npos) << s;
  EXPECT_EQ(s.find("Claims that contradict the motion"), std::string::npos) << s;
  EXPECT_EQ(s.find("Foreign participant"), std::string::npos) << s;
  EXPECT_EQ(s.find("States that contradict the motion"), std::string::npos) << s;
  EXPECT_EQ(s.find("ghost2"), std::string::npos) << s;
  EXPECT_EQ(s.find("Trust: without --secure"), std::string::npos) << s;
  EXPECT_EQ(result_of(r.probe, "heard"), 0) << "a plain participant heard the secure fleet\n" << r.probe;
  EXPECT_GT(result_of(r.probe, "written"), 100) << r.probe;  // it did try
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> const char* {
      const std::string prefix = std::string(name) + "=";
      return a.rfind(prefix, 0) == 0 ? argv[i] + prefix.size() : nullptr;
    };
    if (const char* v = value("--vendor")) g_options.vendor = v;
    if (const char* v = value("--domain")) g_options.domain = std::atoi(v);
    if (const char* v = value("--probe")) g_options.probe = v;
    if (const char* v = value("--row")) g_options.row = v;
  }
  return RUN_ALL_TESTS();
}
