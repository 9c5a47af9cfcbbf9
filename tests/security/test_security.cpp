// DDS Security, per vendor (docs/security.md):
//   test_security --vendor=cyclonedds|fastdds --domain=N --probe=PATH/security_probe --row=PATH/row
// The suite makes two sets of key material with `row security init` (the fleet's CA, and another CA), then runs
// security_probe processes against each other and reads their RESULT lines:
//
//     car1 (talker) --> car2 (listener)          the fleet, secure, each in its own partition
//     intruder without a certificate              hears nothing, is heard by nobody
//     intruder with another CA's certificate      the same
//     car3 writing in partition car1              its permissions refuse the writer
//     car3 writing "as car1" in its own partition the receiving transport refuses it (wrong_partition)
//     car3 answering a request made to car2       the requesting core refuses it (ResponseHandling::wrong_sender)
//     a capture of lo                             holds the marker in a plain run, never in a secure one
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/if_ether.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct SuiteOptions {
  std::string vendor = "cyclonedds";
  int domain = 121;
  std::string probe;
  std::string row;
};
SuiteOptions g_options;

/// The key material of the suite: the fleet's CA and another one, made once per run.
struct Keys {
  fs::path root;
  fs::path fleet;  // CA + car1, car2, car3, fleet
  fs::path other;  // another CA + car1, car9
};
Keys g_keys;

/// A probe process: started with posix_spawn, its output in files, always reaped.
class Probe {
 public:
  Probe(const std::string& name, std::vector<std::string> args) : out_(g_keys.root / (name + ".out")) {
    err_ = g_keys.root / (name + ".err");
    std::vector<std::string> all{g_options.probe, "--vendor=" + g_options.vendor,
                                 "--domain=" + std::to_string(g_options.domain)};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_addopen(&actions, 2, err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (posix_spawn(&pid_, all[0].c_str(), &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  Probe(const Probe&) = delete;
  Probe& operator=(const Probe&) = delete;
  ~Probe() {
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
        ::kill(pid_, SIGKILL);
        (void)::waitpid(pid_, nullptr, 0);
        code_ = -1;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds{20});
      }
    }
    return code_;
  }

  /// @return the key=value pairs of the RESULT line (after wait()); a missing key reads as 0.
  std::map<std::string, long> result() const {
    std::map<std::string, long> values;
    std::ifstream in(out_);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("RESULT ", 0) != 0) continue;
      std::istringstream fields(line.substr(7));
      std::string field;
      while (fields >> field) {
        const auto eq = field.find('=');
        if (eq != std::string::npos) values[field.substr(0, eq)] = std::stol(field.substr(eq + 1));
      }
      values["has_result"] = 1;
    }
    return values;
  }
  std::string output() const { return read(out_) + read(err_); }

  /// Waits up to `limit` for a line `line` in the probe's stdout. @return false when the limit passed or the probe
  /// exited without it (its exit code is kept for wait()).
  bool wait_for_line(const std::string& line, std::chrono::seconds limit) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < until) {
      std::istringstream lines(read(out_));
      for (std::string l; std::getline(lines, l);) {
        if (l == line) return true;
      }
      if (exited()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds{20});
    }
    return false;
  }

 private:
  static constexpr int unknown = -1000;
  /// @return true when the process has exited (it is reaped then and its code kept).
  bool exited() {
    if (pid_ <= 0 || code_ != unknown) return true;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return false;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return true;
  }
  static std::string read(const fs::path& p) {
    std::ostringstream s;
    s << std::ifstream(p).rdbuf();
    return s.str();
  }
  fs::path out_;
  fs::path err_;
  pid_t pid_ = -1;
  int code_ = unknown;
};

std::string secure(const fs::path& dir) { return "--secure=" + dir.string(); }

/// Runs `row args...` with its output into `out`. @return its exit code.
int run_row(const std::vector<std::string>& args, std::string& out) {
  const fs::path log = g_keys.root / "row.log";
  std::vector<std::string> all{g_options.row};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, all[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  (void)::waitpid(pid, &status, 0);
  std::ostringstream s;
  s << std::ifstream(log).rdbuf();
  out = s.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class Security : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    g_keys.root = fs::temp_directory_path() / ("row-security-test-" + std::to_string(::getpid()));
    fs::remove_all(g_keys.root);
    fs::create_directories(g_keys.root);
    g_keys.fleet = g_keys.root / "fleet";
    g_keys.other = g_keys.root / "other";
    std::string out;
    ASSERT_EQ(run_row({"security", "init", g_keys.fleet.string(), "--vehicles=car1,car2,car3"}, out), 0) << out;
    ASSERT_EQ(run_row({"security", "init", g_keys.other.string(), "--vehicles=car1,car9"}, out), 0) << out;
  }
  static void TearDownTestSuite() { fs::remove_all(g_keys.root); }
};

// No verdict here depends on how long discovery and the secure handshakes take (a loaded machine makes them take
// tens of seconds): a probe ends on what it saw (--until=KEY:N, e.g. N samples from its talker) and a talker once
// the test has made its stop file (--until-file) after the listeners it feeds are done. kProbeLimit is each probe's
// --limit, a hang bound of its loop, not a window; kBound, the bound of every wait on a probe, adds a margin for the
// participant's creation and teardown (secure ones took over 20 s under a load of 100-270 on 2 cores). Both only
// matter when something hangs; on an idle machine a probe ends within a few seconds.
constexpr std::chrono::seconds kProbeLimit{60};
constexpr std::chrono::seconds kBound = kProbeLimit + std::chrono::seconds{60};
const std::string kLimit = "--limit=" + std::to_string(kProbeLimit.count());
/// The samples from its talker after which a listener ends (two per period: state and request, so 1 s at 20 Hz).
constexpr int kHeard = 40;

/// @return --until=from_ID:kHeard, the end of a listener of `id`.
std::string until_heard(const std::string& id) { return "--until=from_" + id + ":" + std::to_string(kHeard); }

/// A stop file for the talkers of one test: they talk until the test makes it (make()), after their listeners ended.
class StopFile {
 public:
  explicit StopFile(const std::string& name) : path_(g_keys.root / (name + ".stop")) { fs::remove(path_); }
  ~StopFile() { fs::remove(path_); }
  std::string flag() const { return "--until-file=" + path_.string(); }
  void make() const { std::ofstream(path_) << "stop\n"; }

 private:
  fs::path path_;
};

TEST_F(Security, InitMakesEveryFileAndSignsThem) {
  for (const char* f : {"ca_cert.pem", "ca_key.pem", "governance.xml", "governance.p7s"}) {
    EXPECT_TRUE(fs::exists(g_keys.fleet / f)) << f;
  }
  for (const char* id : {"car1", "car2", "car3", "fleet"}) {
    for (const char* f : {"cert.pem", "key.pem", "permissions.xml", "permissions.p7s"}) {
      EXPECT_TRUE(fs::exists(g_keys.fleet / id / f)) << id << "/" << f;
    }
  }
  std::ostringstream permissions;
  permissions << std::ifstream(g_keys.fleet / "car1" / "permissions.xml").rdbuf();
  const std::string text = permissions.str();
  EXPECT_NE(text.find("<subject_name>CN=car1,O=row,C=NL</subject_name>"), std::string::npos);  // no spaces
  EXPECT_NE(text.find("<partition>car1</partition>"), std::string::npos);
  EXPECT_NE(text.find("<partition>s*.car1</partition>"), std::string::npos);  // its road segments' state
  std::string out;
  EXPECT_EQ(run_row({"security", "init", g_keys.fleet.string(), "--vehicles=car1"}, out), 2) << out;  // not over a CA
}

TEST_F(Security, SecureVehiclesHearEachOther) {
  StopFile stop("baseline");
  Probe listener("baseline_listener",
                 {"--role=listener", "--id=car2", secure(g_keys.fleet), kLimit, until_heard("car1")});
  Probe talker("baseline_talker", {"--role=talker", "--id=car1", secure(g_keys.fleet), kLimit, stop.flag()});
  ASSERT_EQ(listener.wait(kBound), 0) << listener.output();
  stop.make();
  ASSERT_EQ(talker.wait(kBound), 0) << talker.output();
  auto r = listener.result();
  EXPECT_GT(r["from_car1"], 20) << listener.output();
  EXPECT_EQ(r["refused"], 0);
}

/// An outsider pair: its listener's and its talker's ids, and the security flag they run with ("" for none).
struct Outsiders {
  std::string listener_id;
  std::string talker_id;
  std::string secure_flag;
};

/// Runs a fleet pair (listener car2, talker `fleet_talker`, both with the fleet's keys) beside `outsiders`, all four
/// at once; each pair must hear itself and neither must hear the other. `tag` names the probes.
///
/// Every probe runs until the stop file exists, which the test makes once both listeners heard their own talker
/// kHeard times: so each listener was listening while the other pair's talker was talking and demonstrably heard
/// by its own listener, however long each pair's discovery (and the fleet's handshake) took.
void expect_pairs_apart(const std::string& tag, const std::string& fleet_talker, const Outsiders& outsiders) {
  auto with_flag = [&](std::vector<std::string> args) {
    if (!outsiders.secure_flag.empty()) args.push_back(outsiders.secure_flag);
    return args;
  };
  StopFile stop(tag);
  Probe listener(tag + "_fleet_listener", {"--role=listener", "--id=car2", secure(g_keys.fleet), kLimit,
                                           until_heard(fleet_talker), stop.flag()});
  Probe talker(tag + "_fleet_talker",
               {"--role=talker", "--id=" + fleet_talker, secure(g_keys.fleet), kLimit, stop.flag()});
  Probe eavesdropper(tag + "_listener", with_flag({"--role=listener", "--id=" + outsiders.listener_id, kLimit,
                                                   until_heard(outsiders.talker_id), stop.flag()}));
  Probe intruder(tag + "_talker", with_flag({"--role=talker", "--id=" + outsiders.talker_id, kLimit, stop.flag()}));
  ASSERT_TRUE(listener.wait_for_line("REACHED", kBound)) << listener.output();
  ASSERT_TRUE(eavesdropper.wait_for_line("REACHED", kBound)) << eavesdropper.output();
  stop.make();
  ASSERT_EQ(listener.wait(kBound), 0) << listener.output();
  ASSERT_EQ(eavesdropper.wait(kBound), 0) << eavesdropper.output();
  ASSERT_EQ(talker.wait(kBound), 0) << talker.output();
  ASSERT_EQ(intruder.wait(kBound), 0) << intruder.output();
  auto fleet = listener.result();
  auto spy = eavesdropper.result();
  EXPECT_GT(fleet["from_" + fleet_talker], 20) << "the fleet itself must work, or the zeros below prove nothing";
  EXPECT_EQ(fleet["from_" + outsiders.talker_id], 0) << listener.output();
  EXPECT_GT(spy["from_" + outsiders.talker_id], 20) << "the outsiders hear each other: the eavesdropper works";
  EXPECT_EQ(spy["from_" + fleet_talker], 0) << eavesdropper.output();
  EXPECT_EQ(spy["refused"], 0);
}

// An outsider with no certificate: a plain participant. It must neither hear the fleet nor be heard by it.
TEST_F(Security, AParticipantWithoutCertificateGetsNothingAndIsNotHeard) {
  expect_pairs_apart("nocert", "car1", Outsiders{"spy", "car3", ""});
}

// An outsider with a certificate of another CA (even one that says CN=car1): authentication fails both ways.
TEST_F(Security, AParticipantWithAnotherCasCertificateGetsNothingAndIsNotHeard) {
  expect_pairs_apart("otherca", "car3", Outsiders{"car1", "car9", secure(g_keys.other)});
}

// A vehicle of the fleet cannot publish in another vehicle's partition: its own permissions refuse the writer.
// The listener listens until the forger is done (refused, or, were it not, after its 5 s window of talk).
TEST_F(Security, WritingIntoAnotherVehiclesPartitionIsRefused) {
  StopFile stop("partition");
  Probe listener("partition_listener", {"--role=listener", "--id=car2", secure(g_keys.fleet), kLimit, stop.flag()});
  Probe forger("partition_forger", {"--role=talker", "--id=car1", "--identity=car3", "--partition=car1",
                                    secure(g_keys.fleet), "--limit=5"});
  EXPECT_EQ(forger.wait(kBound), 2) << forger.output();
  stop.make();
  ASSERT_EQ(listener.wait(kBound), 0) << listener.output();
  EXPECT_EQ(listener.result()["accepted"], 0) << listener.output();
}

// A vehicle of the fleet writing in its own partition but in another vehicle's name: the receiving transport
// refuses every such sample (Refusal::wrong_partition).
TEST_F(Security, WritingInAnotherVehiclesNameIsRefusedByTheTransport) {
  StopFile stop("name");
  Probe listener("name_listener", {"--role=listener", "--id=car2", secure(g_keys.fleet), kLimit,
                                   "--until=wrong_partition:" + std::to_string(kHeard)});
  Probe liar("name_liar", {"--role=talker", "--id=car3", "--as=car1", secure(g_keys.fleet), kLimit, stop.flag()});
  ASSERT_EQ(listener.wait(kBound), 0) << listener.output();
  stop.make();
  ASSERT_EQ(liar.wait(kBound), 0) << liar.output();
  auto r = listener.result();
  EXPECT_EQ(r["from_car1"], 0) << listener.output();
  EXPECT_EQ(r["accepted"], 0);
  EXPECT_GT(r["wrong_partition"], 20) << listener.output();
}

// car1 asks car2, who is not there; car3 answers in its own name (the transport lets it through, the core refuses
// it: wrong_sender) and in car2's name (the transport refuses it: wrong_partition). Nothing is accepted.
// The requester ends once it has seen both refusals (twice each: it asks once a second), the liars after it.
TEST_F(Security, AResponseInAnotherVehiclesNameIsRefused) {
  StopFile stop("response");
  Probe ego("response_ego", {"--role=requester", "--id=car1", "--peer=car2", secure(g_keys.fleet), kLimit,
                             "--until=handling_wrong_sender:2,wrong_partition:2"});
  Probe honest_liar("response_liar_own_name",
                    {"--role=liar", "--id=car3", "--answer-for=car2", secure(g_keys.fleet), kLimit, stop.flag()});
  Probe impostor("response_liar_car2", {"--role=liar", "--id=car3", "--as=car2", "--answer-for=car2",
                                        secure(g_keys.fleet), kLimit, stop.flag()});
  ASSERT_EQ(ego.wait(kBound), 0) << ego.output();
  stop.make();
  ASSERT_EQ(honest_liar.wait(kBound), 0) << honest_liar.output();
  ASSERT_EQ(impostor.wait(kBound), 0) << impostor.output();
  auto r = ego.result();
  EXPECT_GT(r["handling_wrong_sender"], 0) << ego.output();
  EXPECT_EQ(r["handling_accepted"], 0) << ego.output();
  EXPECT_GT(r["wrong_partition"], 0) << ego.output();
}

/// Captures every frame on `lo` (AF_PACKET) while it lives. Needs CAP_NET_RAW: root inside scripts/netns-run.
class LoopbackCapture {
 public:
  LoopbackCapture() {
    fd_ = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
    if (fd_ < 0) return;
    sockaddr_ll where{};
    where.sll_family = AF_PACKET;
    where.sll_protocol = htons(ETH_P_ALL);
    where.sll_ifindex = static_cast<int>(if_nametoindex("lo"));
    timeval timeout{0, 100000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&where), sizeof where) != 0) {
      ::close(fd_);
      fd_ = -1;
      return;
    }
    thread_ = std::thread([this] {
      std::vector<char> frame(65536);
      while (!stop_) {
        const ssize_t n = ::recv(fd_, frame.data(), frame.size(), 0);
        if (n > 0 && bytes_.size() < (64u << 20)) bytes_.append(frame.data(), static_cast<std::size_t>(n));
      }
    });
  }
  ~LoopbackCapture() { stop(); }
  bool ok() const { return fd_ >= 0; }
  /// Stops capturing. @return everything captured.
  const std::string& stop() {
    if (thread_.joinable()) {
      stop_ = true;
      thread_.join();
    }
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    return bytes_;
  }

 private:
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::string bytes_;
};

/// @return how often `needle` occurs in `haystack`.
std::size_t occurrences(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

// The same talker and listener, plain then secure, with a capture of lo each time: the request's addressee is a
// marker that only the payload carries (vehicle ids also appear in certificates and participant names, which
// DDS Security does not hide). The plain capture must hold it (or the test could never fail), the secure one not.
TEST_F(Security, AnEncryptedRunShowsNoPlaintextPayloadOnLoopback) {
  const std::string marker = "zzPlainMarker42";
  const std::string until_marker = "--until=to_marker:" + std::to_string(kHeard / 2);  // the requests alone
  {
    LoopbackCapture probe_socket;
    if (!probe_socket.ok()) GTEST_SKIP() << "no AF_PACKET socket (needs root, as scripts/netns-run gives)";
  }
  std::string plain;
  {
    LoopbackCapture capture;
    StopFile stop("capture_plain");
    Probe listener("capture_plain_listener", {"--role=listener", "--id=car2", "--to=" + marker, kLimit, until_marker});
    Probe talker("capture_plain_talker", {"--role=talker", "--id=car1", "--to=" + marker, kLimit, stop.flag()});
    ASSERT_EQ(listener.wait(kBound), 0) << listener.output();
    stop.make();
    ASSERT_EQ(talker.wait(kBound), 0) << talker.output();
    EXPECT_GT(listener.result()["to_marker"], 10) << listener.output();
    plain = capture.stop();
  }
  std::string encrypted;
  long heard = 0;
  {
    LoopbackCapture capture;
    StopFile stop("capture_secure");
    Probe listener("capture_secure_listener",
                   {"--role=listener", "--id=car2", "--to=" + marker, secure(g_keys.fleet), kLimit, until_marker});
    Probe talker("capture_secure_talker",
                 {"--role=talker", "--id=car1", "--to=" + marker, secure(g_keys.fleet), kLimit, stop.flag()});
    ASSERT_EQ(listener.wait(kBound), 0) << listener.output();
    stop.make();
    ASSERT_EQ(talker.wait(kBound), 0) << talker.output();
    heard = listener.result()["to_marker"];
    encrypted = capture.stop();
  }
  EXPECT_GT(occurrences(plain, marker), 10u) << "captured " << plain.size() << " bytes in the plain run";
  EXPECT_GT(heard, 10) << "the secure listener must have received the marker, or the capture proves nothing";
  EXPECT_GT(encrypted.size(), 10000u) << "the secure run must have been captured";
  EXPECT_EQ(occurrences(encrypted, marker), 0u) << "captured " << encrypted.size() << " bytes in the secure run";
  RecordProperty("plain_capture_bytes", static_cast<int>(plain.size()));
  RecordProperty("secure_capture_bytes", static_cast<int>(encrypted.size()));
}

// A secure fleet that mixes vendors fails upstream (the Fast DDS side starting the handshake): refused at once,
// exit code 2, naming the upstream issues.
TEST_F(Security, ASecureMixedFleetIsRefusedNamingTheUpstreamIssues) {
  for (const char* command : {"fleet", "vehicle"}) {
    std::string out;
    std::vector<std::string> args{command, "--vendor=mixed", secure(g_keys.fleet)};
    if (std::string{command} == "vehicle") args.push_back("--index=0");
    EXPECT_EQ(run_row(args, out), 2) << out;
    EXPECT_NE(out.find("cyclonedds#701"), std::string::npos) << out;
    EXPECT_NE(out.find("#1547"), std::string::npos) << out;
    EXPECT_NE(out.find("Fast-DDS#3259"), std::string::npos) << out;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* key) { return a.substr(std::strlen(key)); };
    if (a.rfind("--vendor=", 0) == 0)
      g_options.vendor = value("--vendor=");
    else if (a.rfind("--domain=", 0) == 0)
      g_options.domain = std::stoi(value("--domain="));
    else if (a.rfind("--probe=", 0) == 0)
      g_options.probe = value("--probe=");
    else if (a.rfind("--row=", 0) == 0)
      g_options.row = value("--row=");
  }
  return RUN_ALL_TESTS();
}
