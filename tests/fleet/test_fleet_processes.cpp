// `row fleet` as a user runs it: vehicle processes over DDS. Every wait is bounded; the fleet is killed by its pid
// if it overstays; the test checks that no process it started outlives it.
//   test_fleet_processes --row=PATH --domain=N [--vendor=V]
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

extern char** environ;

namespace {

struct Options {
  std::string row;
  std::string vendor = "cyclonedds";
  std::string scenarios = "scenarios";
  int domain = 70;
} g_options;

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

// Hang bounds of the start-up, not timing assertions: on an idle machine 21 vehicle processes appear within about a
// second and join within about two; on a loaded one (the flake hunt, docs/testing.md) both took over 20 s. The
// fleet itself gets the join bound as its --startup-bound.
constexpr seconds kStartBound{60};
constexpr seconds kJoinBound{120};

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
  explicit Fleet(std::vector<std::string> args)
      : out_path_("/tmp/row-fleet-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++) + ".txt") {
    std::vector<std::string> argv{g_options.row, "fleet", "--quiet", "--domain=" + std::to_string(g_options.domain),
                                  "--startup-bound=" + std::to_string(kJoinBound.count())};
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
  // Waits until the output holds `text`. @return whether it did within `limit`.
  bool await_output(const std::string& text, Clock::duration limit) const {
    const auto until = Clock::now() + limit;
    while (Clock::now() < until) {
      if (output().find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(milliseconds{20});
    }
    return false;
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

// @return when process `pid` started, in clock ticks since boot (/proc/PID/stat, field 22); -1 if it is gone.
long long start_ticks(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  std::getline(in, stat);
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream fields(stat.substr(close + 2));  // field 3 on
  std::string f;
  for (int i = 3; i <= 22 && fields >> f; ++i) {
    if (i == 22) return std::stoll(f);
  }
  return -1;
}

// --spawn-interval: the vehicles start one by one, at least the interval apart (the spread of their start times
// can only grow on a loaded machine), and the run is the same: the trace digest of the paced run is the one of a
// run started at once.
TEST(FleetProcesses, APacedStartStartsTheVehiclesApartAndRunsTheSame) {
  auto digest = [](const std::string& out) {
    const auto at = out.find("digest ");
    return at == std::string::npos ? std::string{} : out.substr(at + 7, 16);
  };
  Fleet at_once({"--vendor=" + g_options.vendor, "--until=1"});
  ASSERT_GT(at_once.pid(), 0);
  ASSERT_EQ(at_once.wait(seconds{120}), 0) << at_once.output();
  const std::string reference = digest(at_once.output());
  ASSERT_EQ(reference.size(), 16u) << at_once.output();

  Fleet paced({"--vendor=" + g_options.vendor, "--until=1", "--spawn-interval=0.2"});
  ASSERT_GT(paced.pid(), 0);
  const auto kids = paced.await_vehicles(21, seconds{60});  // lockstep vehicles stay until the closing tick
  ASSERT_EQ(kids.size(), 21u) << paced.output();
  long long first = -1, last = -1;
  for (pid_t k : kids) {
    const long long t = start_ticks(k);
    ASSERT_GE(t, 0);
    first = first < 0 ? t : std::min(first, t);
    last = std::max(last, t);
  }
  const double spread_s = static_cast<double>(last - first) / static_cast<double>(::sysconf(_SC_CLK_TCK));
  EXPECT_GE(spread_s, 20 * 0.2 - 0.05) << "21 vehicles 0.2 s apart started within " << spread_s << " s";
  ASSERT_EQ(paced.wait(seconds{120}), 0) << paced.output();
  EXPECT_EQ(digest(paced.output()), reference) << paced.output();
}

pid_t vehicle_with_index(const std::vector<pid_t>& kids, int index) {
  for (pid_t k : kids) {
    if (cmdline(k).find("--index=" + std::to_string(index) + " ") != std::string::npos) return k;
  }
  return -1;
}

// A vehicle killed mid-run is lost: the fleet names it, goes on without it to the end, and ends everything.
// Mid-run is just after the join: 1200 steps follow, which no machine runs in the instant the kill takes (a fixed
// sleep after the start was before the join on a loaded machine, and could be after the end on a fast one).
TEST(FleetProcesses, AKilledVehicleIsLostAndTheRunGoesOn) {
  Fleet fleet({"--vendor=" + g_options.vendor, "--until=120"});
  ASSERT_GT(fleet.pid(), 0);
  const auto kids = fleet.await_vehicles(21, kStartBound);
  ASSERT_EQ(kids.size(), 21U);
  ASSERT_TRUE(fleet.await_output("Join: all 21 vehicles ready", kJoinBound)) << fleet.output();
  const pid_t victim = vehicle_with_index(kids, 5);
  ASSERT_GT(victim, 0) << "no vehicle with --index=5";
  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  const int code = fleet.wait(seconds{180});  // 1200 steps; a hang bound
  const std::string out = fleet.output();
  EXPECT_EQ(code, 3) << out;  // a vehicle the scenario did not expect to lose
  EXPECT_NE(out.find("(pid " + std::to_string(victim) + ") was killed by signal"), std::string::npos) << out;
  EXPECT_NE(out.find("lost t3 at step"), std::string::npos) << out;  // index 5 is t3
  EXPECT_NE(out.find("Run: completed after 1200 steps"), std::string::npos) << out;
  for (pid_t k : kids) EXPECT_FALSE(alive(k)) << "vehicle process " << k << " outlived the fleet";
}

// A vehicle stopped mid-run (SIGSTOP) is lost after the loss bound; the run goes on and the stopped process is
// ended with the rest.
TEST(FleetProcesses, AFrozenVehicleIsLostAndTheFleetEndsCleanly) {
  Fleet fleet({"--vendor=" + g_options.vendor, "--until=120", "--loss-bound=2"});
  ASSERT_GT(fleet.pid(), 0);
  const auto kids = fleet.await_vehicles(21, kStartBound);
  ASSERT_EQ(kids.size(), 21U);
  ASSERT_TRUE(fleet.await_output("Join: all 21 vehicles ready", kJoinBound)) << fleet.output();
  const pid_t frozen = vehicle_with_index(kids, 7);
  ASSERT_GT(frozen, 0);
  ASSERT_EQ(::kill(frozen, SIGSTOP), 0);
  const int code = fleet.wait(seconds{180});  // 1200 steps; a hang bound
  const std::string out = fleet.output();
  EXPECT_EQ(code, 3) << out;
  EXPECT_NE(out.find("lost t5 at step"), std::string::npos) << out;  // index 7 is t5
  EXPECT_NE(out.find("no report within 2000 ms"), std::string::npos) << out;
  EXPECT_NE(out.find("Run: completed after 1200 steps"), std::string::npos) << out;
  for (pid_t k : kids) EXPECT_FALSE(alive(k)) << "vehicle process " << k << " outlived the fleet";
}

// Issue 5: killing or freezing f2 during the feedback window never leads to a merge into its negotiable area; the
// ego stays in its lane and the reason (declined, peer_lost) is in the trace. Real time, so that the 3 s window is
// 3 s on the wall clock (scenarios/kill-f2-in-window.textproto).
void break_f2_in_the_window(int signal) {
  Fleet fleet({g_options.scenarios + "/kill-f2-in-window.textproto", "--vendor=" + g_options.vendor, "--watch"});
  ASSERT_GT(fleet.pid(), 0);
  const auto kids = fleet.await_vehicles(2, seconds{20});
  ASSERT_EQ(kids.size(), 2U);
  // In the window: the fleet has recorded the ego's request (sent at 0.1 s; recorded about two steps later), and
  // the window closes at 3.1 s. A hang bound, not a timing: the kill follows the request line at once.
  ASSERT_TRUE(fleet.await_output(": request ego->f2 #1 ", seconds{60})) << fleet.output();
  const pid_t f2 = vehicle_with_index(kids, 1);
  ASSERT_GT(f2, 0);
  ASSERT_EQ(::kill(f2, signal), 0);
  const int code = fleet.wait(seconds{60});
  const std::string out = fleet.output();
  EXPECT_NE(out.find("Expectations of the scenario: all met"), std::string::npos) << out;
  EXPECT_EQ(out.find("ego        new      completed"), std::string::npos) << out;
  EXPECT_TRUE(code == 0 || code == 3) << out;
  for (pid_t k : kids) EXPECT_FALSE(alive(k)) << "vehicle process " << k << " outlived the fleet";
}

TEST(FleetProcesses, KillingF2InTheFeedbackWindowNeverLetsTheEgoIn) { break_f2_in_the_window(SIGKILL); }
TEST(FleetProcesses, FreezingF2InTheFeedbackWindowNeverLetsTheEgoIn) { break_f2_in_the_window(SIGSTOP); }

TEST(FleetProcesses, CtrlCEndsEveryProcess) {
  Fleet fleet({"--vendor=" + g_options.vendor, "--until=600"});
  ASSERT_GT(fleet.pid(), 0);
  const auto kids = fleet.await_vehicles(21, kStartBound);
  ASSERT_EQ(kids.size(), 21U);
  std::this_thread::sleep_for(seconds{1});
  ASSERT_EQ(::kill(fleet.pid(), SIGINT), 0);
  const int code = fleet.wait(seconds{20});
  EXPECT_EQ(code, 4) << fleet.output();
  for (pid_t k : kids) EXPECT_FALSE(alive(k)) << "vehicle process " << k << " outlived the fleet";
}

/// @return what each descriptor from 3 up of `pid` refers to ("socket:[123]", "pipe:[45]", a path), without
/// devices: two processes that opened the same device or library each hold one of their own.
std::vector<std::string> open_files(pid_t pid) {
  std::vector<std::string> out;
  const std::string dir = "/proc/" + std::to_string(pid) + "/fd";
  for (int fd = 3; fd < 4096; ++fd) {
    char target[4096];
    const ssize_t n = ::readlink((dir + "/" + std::to_string(fd)).c_str(), target, sizeof target - 1);
    if (n <= 0) continue;
    std::string t(target, static_cast<std::size_t>(n));
    if (t.rfind("/dev/", 0) != 0) out.push_back(t);
  }
  return out;
}

// Issue 18: a vehicle gets its standard streams from the fleet and nothing else: none of the fleet's DDS sockets,
// pipes or files (the trace) is open in a vehicle process. A socket or pipe inherited across exec keeps its inode.
TEST(FleetProcesses, VehiclesHoldNoDescriptorOfTheFleet) {
  Fleet fleet({"--vendor=" + g_options.vendor, "--until=600",
               "--trace=/tmp/row-fd-test-" + std::to_string(::getpid()) + ".trace"});
  ASSERT_GT(fleet.pid(), 0);
  const auto kids = fleet.await_vehicles(21, kStartBound);
  ASSERT_EQ(kids.size(), 21U);
  ASSERT_TRUE(fleet.await_output("Join: all 21 vehicles ready", kJoinBound)) << fleet.output();
  const auto parents = open_files(fleet.pid());
  EXPECT_FALSE(parents.empty()) << "the fleet holds no socket: the test would prove nothing";
  for (pid_t k : kids) {
    for (const auto& f : open_files(k)) {
      EXPECT_EQ(std::count(parents.begin(), parents.end(), f), 0) << "vehicle " << k << " holds the fleet's " << f;
    }
  }
  ASSERT_EQ(::kill(fleet.pid(), SIGINT), 0);
  EXPECT_EQ(fleet.wait(seconds{20}), 4) << fleet.output();
  std::remove(("/tmp/row-fd-test-" + std::to_string(::getpid()) + ".trace").c_str());
}

// ---- Issue 19: the lifecycle of a fleet's processes (suite FleetLifecycle, a domain of its own in CMakeLists) ----

/// @return whether `pid` is gone: no such process, or a zombie (an orphan waits for init to reap it).
bool gone(pid_t pid) {
  if (::kill(pid, 0) != 0) return true;
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  std::getline(in, stat);
  const auto close = stat.rfind(')');
  return close == std::string::npos || stat.substr(close + 2, 1) == "Z";
}

/// Waits until every one of `pids` is gone. @return those still there after `limit`.
std::vector<pid_t> await_gone(const std::vector<pid_t>& pids, Clock::duration limit) {
  const auto until = Clock::now() + limit;
  std::vector<pid_t> left = pids;
  while (!left.empty() && Clock::now() < until) {
    left.erase(std::remove_if(left.begin(), left.end(), gone), left.end());
    if (!left.empty()) std::this_thread::sleep_for(milliseconds{20});
  }
  return left;
}

/// Runs `row ARGS...` to its end (killed after `limit`). @return its exit code (-1: killed) and its output.
std::pair<int, std::string> run_row(const std::vector<std::string>& args, Clock::duration limit) {
  const std::string out_path = "/tmp/row-lifecycle-out-" + std::to_string(::getpid()) + ".txt";
  std::vector<std::string> argv{g_options.row};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c;
  for (auto& a : argv) c.push_back(a.data());
  c.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, c[0], &fa, nullptr, c.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (spawned != 0) return {-1, "cannot start " + g_options.row};
  int code = -1;
  const auto until = Clock::now() + limit;
  for (;;) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      break;
    }
    if (Clock::now() > until) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      break;
    }
    std::this_thread::sleep_for(milliseconds{20});
  }
  std::ostringstream out;
  out << std::ifstream(out_path).rdbuf();
  std::remove(out_path.c_str());
  return {code, out.str()};
}

/// @return the step count `row trace summary` reports for the trace at `path` ("steps: N"), or -1 when it cannot
/// read it; `out` receives its output.
long trace_steps(const std::string& path, std::string& out) {
  int code = 0;
  std::tie(code, out) = run_row({"trace", "summary", path}, seconds{30});
  const auto at = out.find("steps: ");
  // A killed fleet's trace has no end record: the summary covers what it holds and says it is incomplete (exit 2).
  if ((code != 0 && out.find("without its end record (footer): incomplete") == std::string::npos) ||
      at == std::string::npos) {
    return -1;
  }
  return std::stol(out.substr(at + 7));
}

std::string lifecycle_trace_path(const char* name) {
  return "/tmp/row-lifecycle-" + std::to_string(::getpid()) + "-" + name + ".trace";
}

/// Kills `row fleet ARGS` with SIGKILL once it has recorded some steps: every vehicle must be gone within 10 s (they
/// die with their parent), and the trace must still read, with at least the steps it had before the kill.
void kill_the_fleet(std::vector<std::string> args, std::size_t vehicles, const char* name) {
  const std::string trace = lifecycle_trace_path(name);
  args.push_back("--trace=" + trace);
  Fleet fleet(args);
  ASSERT_GT(fleet.pid(), 0);
  const auto kids = fleet.await_vehicles(vehicles, kStartBound);
  ASSERT_EQ(kids.size(), vehicles) << fleet.output();
  ASSERT_TRUE(fleet.await_output("Join: all " + std::to_string(vehicles) + " vehicles ready", kJoinBound))
      << fleet.output();
  // Steps are flushed as they are released: wait (bounded) until the live trace reads with ten steps or more.
  std::string summary;
  long before = -1;
  const auto until = Clock::now() + seconds{60};
  while ((before = trace_steps(trace, summary)) < 10 && Clock::now() < until) {
    std::this_thread::sleep_for(milliseconds{100});
  }
  ASSERT_GE(before, 10) << summary;
  const pid_t fleet_pid = fleet.pid();
  ASSERT_EQ(::kill(fleet_pid, SIGKILL), 0);
  EXPECT_EQ(fleet.wait(seconds{10}), -1);
  std::filesystem::remove_all(std::filesystem::temp_directory_path() / ("row-fleet-" + std::to_string(fleet_pid)));
  const auto left = await_gone(kids, seconds{10});
  for (pid_t k : left) ADD_FAILURE() << "vehicle process " << k << " outlived its killed fleet: " << cmdline(k);
  for (pid_t k : left) ::kill(k, SIGKILL);  // not ours to reap: init does
  const long after = trace_steps(trace, summary);
  EXPECT_GE(after, before) << summary;
  EXPECT_NE(summary.find("events: 0"), std::string::npos) << summary;  // no footer: the fleet never ended the run
  std::remove(trace.c_str());
}

TEST(FleetLifecycle, AKilledLockstepFleetTakesItsVehiclesAndLeavesItsTrace) {
  kill_the_fleet({"--vendor=" + g_options.vendor, "--until=600"}, 21, "lockstep");
}

TEST(FleetLifecycle, AKilledRealTimeFleetTakesItsVehiclesAndLeavesItsTrace) {
  kill_the_fleet({g_options.scenarios + "/fig2-realtime.textproto", "--vendor=" + g_options.vendor, "--until=300"}, 21,
                 "realtime");
}

// Real time has no step reports: a vehicle stopped with SIGSTOP is lost once its states have been missing for the
// loss bound, the run goes on, and the stopped process is ended. A vehicle killed in the same run is lost at once,
// and its vehicle_exit event carries the run time it was seen at, not 0.
TEST(FleetLifecycle, AStoppedRealTimeVehicleIsLostAndAKilledOnesExitIsStamped) {
  const std::string trace = lifecycle_trace_path("stopped");
  Fleet fleet({g_options.scenarios + "/fig2-realtime.textproto", "--vendor=" + g_options.vendor, "--loss-bound=3",
               "--trace=" + trace});
  ASSERT_GT(fleet.pid(), 0);
  const auto kids = fleet.await_vehicles(21, kStartBound);
  ASSERT_EQ(kids.size(), 21U);
  ASSERT_TRUE(fleet.await_output("Join: all 21 vehicles ready", kJoinBound)) << fleet.output();
  const pid_t stopped = vehicle_with_index(kids, 7);  // t5
  const pid_t killed = vehicle_with_index(kids, 5);   // t3
  ASSERT_GT(stopped, 0);
  ASSERT_GT(killed, 0);
  ASSERT_EQ(::kill(stopped, SIGSTOP), 0);
  ASSERT_EQ(::kill(killed, SIGKILL), 0);
  const int code = fleet.wait(seconds{180});  // 1200 steps; a hang bound
  const std::string out = fleet.output();
  EXPECT_EQ(code, 3) << out;  // vehicles the scenario did not expect to lose
  EXPECT_NE(out.find("lost t5 at step"), std::string::npos) << out;
  EXPECT_NE(out.find("no state within 3000 ms"), std::string::npos) << out;
  EXPECT_NE(out.find("lost t3 at step"), std::string::npos) << out;
  EXPECT_NE(out.find("Run: completed after 200 steps"), std::string::npos) << out;
  for (pid_t k : kids) EXPECT_TRUE(gone(k)) << "vehicle process " << k << " outlived the fleet";
  std::string summary;
  EXPECT_GT(trace_steps(trace, summary), 100) << summary;  // of -1 .. 199 (a step may be empty on a loaded host)
  const auto exit_line = summary.find("vehicle_exit  t3 (pid " + std::to_string(killed) + ")");
  ASSERT_NE(exit_line, std::string::npos) << summary;
  const auto line_start = summary.rfind('\n', exit_line) + 1;
  EXPECT_NE(summary.substr(line_start, 9), "  0.000 s") << summary;
  std::remove(trace.c_str());
}

/// Two fleets on one domain: each must refuse (exit 2) naming the domain, never report a completed run.
void expect_refused(Fleet& fleet, const char* which) {
  const int code = fleet.wait(seconds{60});
  const std::string out = fleet.output();
  EXPECT_EQ(code, 2) << which << ":\n" << out;
  EXPECT_NE(out.find("domain " + std::to_string(g_options.domain) + " is shared with another run"), std::string::npos)
      << which << ":\n"
      << out;
  EXPECT_EQ(out.find("Run: completed"), std::string::npos) << which << ":\n" << out;
}

// The second fleet comes while the first runs (lockstep): the newcomer reads the first one's ticks, the first reads
// the newcomer's vehicles (their initial states, their ready reports).
TEST(FleetLifecycle, TwoLockstepFleetsOnOneDomainBothRefuse) {
  Fleet first({"--vendor=" + g_options.vendor, "--until=600", "--trace=" + lifecycle_trace_path("first")});
  ASSERT_GT(first.pid(), 0);
  ASSERT_TRUE(first.await_output("Join: all 21 vehicles ready", kJoinBound)) << first.output();
  const auto first_kids = children_of(first.pid());
  Fleet second({"--vendor=" + g_options.vendor, "--until=600", "--trace=" + lifecycle_trace_path("second")});
  ASSERT_GT(second.pid(), 0);
  const auto second_kids = second.await_vehicles(21, seconds{5});  // it may refuse before all are seen
  expect_refused(second, "second");
  expect_refused(first, "first");
  for (pid_t k : first_kids) EXPECT_TRUE(gone(k)) << "vehicle process " << k << " outlived the first fleet";
  for (pid_t k : second_kids) EXPECT_TRUE(gone(k)) << "vehicle process " << k << " outlived the second fleet";
  std::remove(lifecycle_trace_path("first").c_str());
  std::remove(lifecycle_trace_path("second").c_str());
}

// Two real-time fleets started together: their vehicles' ready reports meet in both. Two vehicles each (42 vehicle
// processes joining at once took longer than the start-up bound on a loaded host).
TEST(FleetLifecycle, TwoRealTimeFleetsStartedTogetherBothRefuse) {
  const std::string scene = g_options.scenarios + "/kill-f2-in-window.textproto";
  Fleet a({scene, "--vendor=" + g_options.vendor, "--until=300", "--trace=" + lifecycle_trace_path("a")});
  Fleet b({scene, "--vendor=" + g_options.vendor, "--until=300", "--trace=" + lifecycle_trace_path("b")});
  ASSERT_GT(a.pid(), 0);
  ASSERT_GT(b.pid(), 0);
  expect_refused(a, "a");
  expect_refused(b, "b");
  std::remove(lifecycle_trace_path("a").c_str());
  std::remove(lifecycle_trace_path("b").c_str());
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--row=", 0) == 0) g_options.row = a.substr(6);
    if (a.rfind("--vendor=", 0) == 0) g_options.vendor = a.substr(9);
    if (a.rfind("--domain=", 0) == 0) g_options.domain = std::stoi(a.substr(9));
    if (a.rfind("--scenarios=", 0) == 0) g_options.scenarios = a.substr(12);
  }
  return RUN_ALL_TESTS();
}
