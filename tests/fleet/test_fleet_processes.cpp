// `row fleet` as a user runs it: vehicle processes over DDS. Every wait is bounded; the fleet is killed by its pid
// if it overstays; the test checks that no process it started outlives it.
//   test_fleet_processes --row=PATH --domain=N [--vendor=V]
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

struct Options {
  std::string row;
  std::string vendor = "cyclonedds";
  int domain = 70;
} g_options;

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

std::vector<pid_t> children_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> out;
  pid_t p;
  while (in >> p) out.push_back(p);
  return out;
}

bool alive(pid_t pid) { return ::kill(pid, 0) == 0; }

std::string cmdline(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (auto& c : s) c = c == '\0' ? ' ' : c;
  return s;
}

// A `row fleet` run whose output goes to a file. Killed by pid and reaped if the test ends early.
class Fleet {
 public:
  explicit Fleet(std::vector<std::string> args) : out_path_("/tmp/row-fleet-test-" + std::to_string(::getpid()) + "-" +
                                                            std::to_string(counter_++) + ".txt") {
    std::vector<std::string> argv{g_options.row, "fleet", "--quiet", "--domain=" + std::to_string(g_options.domain)};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (posix_spawn(&pid_, c[0], &fa, nullptr, c.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Fleet() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    std::remove(out_path_.c_str());
  }
  pid_t pid() const { return pid_; }
  // @return the exit code, or -1 if the fleet had to be killed after `limit`.
  int wait(Clock::duration limit) {
    const auto until = Clock::now() + limit;
    while (Clock::now() < until) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(milliseconds{20});
    }
    return -1;
  }
  std::string output() const {
    std::ifstream in(out_path_);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  // Waits until `n` vehicle processes run. @return their pids.
  std::vector<pid_t> await_vehicles(std::size_t n, Clock::duration limit) const {
    const auto until = Clock::now() + limit;
    std::vector<pid_t> kids;
    while (Clock::now() < until) {
      kids = children_of(pid_);
      if (kids.size() >= n) return kids;
      std::this_thread::sleep_for(milliseconds{20});
    }
    return kids;
  }

 private:
  static inline int counter_ = 0;
  std::string out_path_;
  pid_t pid_ = -1;
};

TEST(FleetProcesses, TheDefaultSceneOfTwentyOneProcessesMerges) {
  Fleet fleet({"--vendor=" + g_options.vendor, "--until=40"});
  ASSERT_GT(fleet.pid(), 0);
  const int code = fleet.wait(seconds{120});
  const std::string out = fleet.output();
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("21 vehicles"), std::string::npos) << out;
  EXPECT_NE(out.find("Run: completed after 400 steps"), std::string::npos) << out;
  EXPECT_NE(out.find("ego        new      completed"), std::string::npos) << out;
  EXPECT_NE(out.find("Collisions: none"), std::string::npos) << out;
}

// A shorter run, for the vendors whose steps are slower with 22 participants (Fast DDS, mixed): every step of
// 21 vehicle processes completes, and nothing collides.
TEST(FleetProcesses, TwentyOneProcessesRunOneHundredSteps) {
  Fleet fleet({"--vendor=" + g_options.vendor, "--until=10"});
  ASSERT_GT(fleet.pid(), 0);
  const int code = fleet.wait(seconds{150});
  const std::string out = fleet.output();
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("Run: completed after 100 steps"), std::string::npos) << out;
  EXPECT_NE(out.find("Collisions: none"), std::string::npos) << out;
}

TEST(FleetProcesses, AKilledVehicleIsReportedAndEverythingIsEnded) {
  Fleet fleet({"--vendor=" + g_options.vendor, "--until=600"});
  ASSERT_GT(fleet.pid(), 0);
  const auto kids = fleet.await_vehicles(21, seconds{20});
  ASSERT_EQ(kids.size(), 21U);
  std::this_thread::sleep_for(seconds{2});  // mid-run
  pid_t victim = -1;
  std::string victim_name;
  for (pid_t k : kids) {
    const std::string cmd = cmdline(k);
    if (cmd.find("--index=5 ") != std::string::npos) {
      victim = k;
      victim_name = cmd;
    }
  }
  ASSERT_GT(victim, 0) << "no vehicle with --index=5";
  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  const int code = fleet.wait(seconds{40});
  const std::string out = fleet.output();
  EXPECT_EQ(code, 3) << out;
  EXPECT_NE(out.find("(pid " + std::to_string(victim) + ") was killed by signal"), std::string::npos) << out;
  EXPECT_NE(out.find("ENDED EARLY"), std::string::npos) << out;
  for (pid_t k : kids) EXPECT_FALSE(alive(k)) << "vehicle process " << k << " outlived the fleet";
}

TEST(FleetProcesses, AFrozenVehicleIsNamedAndTheFleetEndsCleanly) {
  Fleet fleet({"--vendor=" + g_options.vendor, "--until=600", "--step-bound=3"});
  ASSERT_GT(fleet.pid(), 0);
  const auto kids = fleet.await_vehicles(21, seconds{20});
  ASSERT_EQ(kids.size(), 21U);
  std::this_thread::sleep_for(seconds{2});
  pid_t frozen = -1;
  for (pid_t k : kids) {
    if (cmdline(k).find("--index=7 ") != std::string::npos) frozen = k;
  }
  ASSERT_GT(frozen, 0);
  ASSERT_EQ(::kill(frozen, SIGSTOP), 0);
  const int code = fleet.wait(seconds{40});
  const std::string out = fleet.output();
  EXPECT_EQ(code, 3) << out;
  EXPECT_NE(out.find("no report within 3000 ms from t5"), std::string::npos) << out;  // index 7 is t5
  for (pid_t k : kids) EXPECT_FALSE(alive(k)) << "vehicle process " << k << " outlived the fleet";
}

TEST(FleetProcesses, CtrlCEndsEveryProcess) {
  Fleet fleet({"--vendor=" + g_options.vendor, "--until=600"});
  ASSERT_GT(fleet.pid(), 0);
  const auto kids = fleet.await_vehicles(21, seconds{20});
  ASSERT_EQ(kids.size(), 21U);
  std::this_thread::sleep_for(seconds{1});
  ASSERT_EQ(::kill(fleet.pid(), SIGINT), 0);
  const int code = fleet.wait(seconds{20});
  EXPECT_EQ(code, 4) << fleet.output();
  for (pid_t k : kids) EXPECT_FALSE(alive(k)) << "vehicle process " << k << " outlived the fleet";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--row=", 0) == 0) g_options.row = a.substr(6);
    if (a.rfind("--vendor=", 0) == 0) g_options.vendor = a.substr(9);
    if (a.rfind("--domain=", 0) == 0) g_options.domain = std::stoi(a.substr(9));
  }
  return RUN_ALL_TESTS();
}
