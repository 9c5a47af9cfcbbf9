// The transport conformance suite: written once, run against every backend (ctest registers it per vendor).
//   test_transport_conformance --vendor=inproc|cyclonedds|fastdds --domain=N [--probe=PATH] [--peer-vendor=V]
// Every wait is bounded; every process started is killed by its pid and reaped.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <dirent.h>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <thread>

#include "row/protocol/requester.hpp"
#include "row/transport/transport.hpp"

extern char** environ;

namespace row::transport {
namespace {

struct SuiteOptions {
  std::string vendor = "inproc";
  std::string peer_vendor;  // vendor of the probe process; defaults to vendor
  int domain = 60;
  std::string probe;  // path of transport_probe
};
SuiteOptions g_options;

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

// The suite's notion of "now", shared with the probe processes: the host's monotonic clock (CLOCK_MONOTONIC is one
// clock for every process of the host), so stamps written by one are judged fairly by the other's validation.
Time now() { return std::chrono::duration_cast<Time>(Clock::now().time_since_epoch()); }

class Conformance : public ::testing::Test {
 protected:
  void SetUp() override {
    if (g_options.vendor == "inproc") bus_ = std::make_shared<InprocBus>();
  }
  std::unique_ptr<Transport> open(const std::string& name) {
    BackendConfig c;
    c.domain_id = g_options.domain;
    c.participant_name = name;
    auto made = Transport::open(g_options.vendor, c, bus_);
    if (auto* e = std::get_if<Error>(&made)) {
      ADD_FAILURE() << "open " << g_options.vendor << ": " << e->message;
      return nullptr;
    }
    return std::move(std::get<std::unique_ptr<Transport>>(made));
  }
  // Drains `t` until `done(received)` holds or `limit` passes. @return whether done held.
  static bool receive_until(Transport& t, std::vector<Incoming>& received,
                            const std::function<bool(const std::vector<Incoming>&)>& done,
                            Clock::duration limit = seconds{10}) {
    const auto until = Clock::now() + limit;
    while (!done(received)) {
      if (Clock::now() > until) return false;
      t.wait_for(milliseconds{20});
      t.drain(now(), received);
    }
    return true;
  }
  template <class T>
  static std::vector<T> messages(const std::vector<Incoming>& in) {
    std::vector<T> out;
    for (const auto& item : in) {
      if (const auto* m = std::get_if<Message>(&item)) {
        if (const auto* x = std::get_if<T>(m)) out.push_back(*x);
      }
    }
    return out;
  }
  // Waits until b hears a's state (discovery done both ways for these two).
  void await_match(Transport& a, Transport& b) {
    VehicleState hello;
    hello.id = "hello";
    std::vector<Incoming> got;
    const auto until = Clock::now() + seconds{10};
    while (messages<VehicleState>(got).empty() && Clock::now() < until) {
      hello.stamp = now();
      a.publish(hello, now());
      b.wait_for(milliseconds{50});
      b.drain(now(), got);
    }
    ASSERT_FALSE(messages<VehicleState>(got).empty()) << "no match within 10 s";
  }

  std::shared_ptr<InprocBus> bus_;
};

VehicleState state(const std::string& id, std::uint64_t seq) {
  VehicleState v;
  v.id = id;
  v.seq = seq;
  v.stamp = now();
  v.position_m = 12.5 + static_cast<double>(seq);
  v.lane = 1;
  v.target_lane = 2;
  v.speed_mps = 19.75;
  v.accel_mps2 = -0.5;
  v.lateral_progress = 0.375;
  return v;
}

bool operator==(const Message& a, const Message& b) {
  return a.index() == b.index() && std::visit(
                                       [&](const auto& x) {
                                         using T = std::decay_t<decltype(x)>;
                                         return x == std::get<T>(b);
                                       },
                                       a);
}

TEST_F(Conformance, EveryMessageTypeArrivesWithEveryField) {
  auto a = open("alice");
  auto b = open("bob");
  ASSERT_TRUE(a && b);
  await_match(*a, *b);
  std::vector<Message> sent;
  sent.emplace_back(state("alice", 7));
  sent.emplace_back(MergeIntent{"alice", 1, 2, now() - seconds{1}, true, now()});
  MergeRequest rq;
  rq.request_id = 0xFFFFFFFFFFULL;
  rq.from = "alice";
  rq.to = "bob";
  rq.target_lane = 2;
  rq.sent_at = now();
  rq.gap_m = 42.25;
  sent.emplace_back(rq);
  MergeResponse rs;
  rs.request_id = 3;
  rs.from = "alice";
  rs.to = "bob";
  rs.decision = Decision::reject;
  rs.reason = RejectReason::busy;
  rs.sent_at = now();
  sent.emplace_back(rs);
  MergeStatus st;
  st.vehicle = "alice";
  st.request_id = 3;
  st.phase = MergePhase::returned;
  st.reason = StatusReason::f2_accelerated;
  st.stamp = now();
  sent.emplace_back(st);
  sent.emplace_back(ClockTick{12, now(), 40});
  sent.emplace_back(StepReport{"alice", 12, 3});
  for (const auto& m : sent) ASSERT_EQ(a->publish(m, now()), Status::ok) << topic_name(topic_of(m));

  std::vector<Incoming> got;
  auto all_types = [&](const std::vector<Incoming>& in) {
    std::set<Topic> topics;
    for (const auto& item : in) {
      if (const auto* m = std::get_if<Message>(&item)) {
        if (!(topic_of(*m) == Topic::vehicle_state && std::get<VehicleState>(*m).id == "hello")) {
          topics.insert(topic_of(*m));
        }
      }
    }
    return topics.size() == topic_count;
  };
  ASSERT_TRUE(receive_until(*b, got, all_types));
  for (const auto& expected : sent) {
    bool found = false;
    for (const auto& item : got) {
      if (const auto* m = std::get_if<Message>(&item); m && *m == expected) found = true;
    }
    EXPECT_TRUE(found) << "no exact copy of " << topic_name(topic_of(expected));
  }
}

TEST_F(Conformance, OrderIsKeptPerWriter) {
  auto a = open("alice");
  auto b = open("bob");
  ASSERT_TRUE(a && b);
  await_match(*a, *b);
  std::vector<Incoming> got;
  // Bursts within the topic's depth (16), each read before the next: reliable delivery keeps every one, in order.
  RequestId next = 1;
  for (int burst = 0; burst < 6; ++burst) {
    for (int i = 0; i < 16; ++i) {
      MergeStatus s;
      s.vehicle = "alice";
      s.request_id = next++;
      s.stamp = now();
      ASSERT_EQ(a->publish(s, now()), Status::ok);
    }
    const std::size_t want = static_cast<std::size_t>(16 * (burst + 1));
    ASSERT_TRUE(receive_until(*b, got, [&](const auto& in) { return messages<MergeStatus>(in).size() >= want; }))
        << "burst " << burst;
  }
  const auto statuses = messages<MergeStatus>(got);
  ASSERT_EQ(statuses.size(), 96U);
  for (std::size_t i = 0; i < statuses.size(); ++i) EXPECT_EQ(statuses[i].request_id, i + 1);
}

TEST_F(Conformance, TwoHundredKeyedVehiclesAreAllSeen) {
  auto a = open("fleet");
  auto b = open("observer");
  ASSERT_TRUE(a && b);
  await_match(*a, *b);
  std::vector<Incoming> got;
  std::set<std::string> seen;
  const auto until = Clock::now() + seconds{15};
  while (seen.size() < 200 && Clock::now() < until) {
    for (int i = 0; i < 200; ++i) a->publish(state("car" + std::to_string(i), 1), now());
    b->wait_for(milliseconds{200});
    b->drain(now(), got);
    for (const auto& v : messages<VehicleState>(got)) {
      if (v.id != "hello") seen.insert(v.id);
    }
  }
  EXPECT_EQ(seen.size(), 200U);
}

TEST_F(Conformance, BadSamplesAreRefusedWithTheirReason) {
  auto a = open("mallory");
  auto b = open("bob");
  ASSERT_TRUE(a && b);
  await_match(*a, *b);
  const std::uint64_t refused_before = b->stats().refused_total();
  struct Case {
    const char* name;
    Message message;
    Refusal reason;
  };
  VehicleState nan_speed = state("mallory", 1);
  nan_speed.speed_mps = std::numeric_limits<double>::quiet_NaN();
  VehicleState far_lane = state("mallory", 2);
  far_lane.lane = 9;
  VehicleState bad_id = state("mal lory!", 3);
  VehicleState future = state("mallory", 4);
  future.stamp = now() + seconds{3600};
  VehicleState too_fast = state("mallory", 5);
  too_fast.speed_mps = 300.0;
  MergeRequest old_version;
  old_version.version = 99;
  old_version.from = "mallory";
  old_version.to = "bob";
  old_version.sent_at = now();
  MergeResponse bad_enum;
  bad_enum.request_id = 1;
  bad_enum.from = "mallory";
  bad_enum.to = "bob";
  bad_enum.decision = static_cast<Decision>(7);
  bad_enum.sent_at = now();
  MergeRequest to_self;
  to_self.from = "mallory";
  to_self.to = "mallory";
  to_self.sent_at = now();
  MergeRequest no_request;  // request id 0 means "no request" (it would make bob grant with grant_request 0)
  no_request.from = "mallory";
  no_request.to = "bob";
  no_request.target_lane = 2;
  no_request.sent_at = now();
  const Case cases[] = {
      {"nan speed", nan_speed, Refusal::not_finite},
      {"lane 9", far_lane, Refusal::unknown_lane},
      {"bad id", bad_id, Refusal::bad_id},
      {"future stamp", future, Refusal::stamp_in_future},
      {"300 m/s", too_fast, Refusal::out_of_range},
      {"version 99", old_version, Refusal::bad_version},
      {"decision 7", bad_enum, Refusal::unknown_enum},
      {"to itself", to_self, Refusal::self_addressed},
      {"request id 0", no_request, Refusal::out_of_range},
  };
  // One case at a time: each bad sample is written alone and the test waits (bounded) until b has refused it. The
  // verdict depends on what arrived, not on order across topics nor on more samples than a key's history keeps
  // (the state topic keeps 4 per key; four of these cases share the key "mallory").
  std::vector<Incoming> got;
  std::uint64_t refused_so_far = refused_before;
  for (const auto& c : cases) {
    EXPECT_EQ(a->publish(c.message, now()), Status::invalid_argument) << c.name << ": publish must refuse it";
    ASSERT_EQ(a->backend().write(c.message), Status::ok) << c.name;  // the raw backend sends it anyway
    const auto reason = static_cast<std::size_t>(c.reason);
    const std::uint64_t reason_before = b->stats().refused[reason];
    EXPECT_TRUE(receive_until(*b, got, [&](const auto&) { return b->stats().refused[reason] > reason_before; }))
        << c.name << ": not refused as " << to_string(c.reason) << " within 10 s";
    EXPECT_EQ(b->stats().refused_total(), refused_so_far + 1) << c.name << ": exactly one refusal";
    refused_so_far = b->stats().refused_total();
  }
  for (const auto& item : got) {
    if (const auto* m = std::get_if<Message>(&item)) {
      if (const auto* v = std::get_if<VehicleState>(m)) EXPECT_EQ(v->id, "hello") << "a bad state reached the core";
      EXPECT_FALSE(std::holds_alternative<MergeRequest>(*m));
      EXPECT_FALSE(std::holds_alternative<MergeResponse>(*m));
    }
  }
  EXPECT_EQ(b->stats().refused_total() - refused_before, std::size(cases));
}

TEST_F(Conformance, ClosingABackendReportsItsVehiclesLost) {
  auto a = open("leaver");
  auto b = open("bob");
  ASSERT_TRUE(a && b);
  await_match(*a, *b);
  std::vector<Incoming> got;
  a->publish(state("leaver", 1), now());
  ASSERT_TRUE(receive_until(*b, got, [](const auto& in) {
    for (const auto& item : in) {
      if (const auto* m = std::get_if<Message>(&item)) {
        if (const auto* v = std::get_if<VehicleState>(m); v && v->id == "leaver") return true;
      }
    }
    return false;
  }));
  a.reset();
  auto lost = [](const std::vector<Incoming>& in) {
    for (const auto& item : in) {
      if (const auto* e = std::get_if<PeerEvent>(&item); e && e->peer == "leaver" && !e->alive) return true;
    }
    return false;
  };
  EXPECT_TRUE(receive_until(*b, got, lost, seconds{5})) << "no PeerEvent{leaver, lost} within 5 s";
}

// A child process, killed by its pid and reaped on every exit path.
class Child {
 public:
  explicit Child(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~Child() { kill_and_reap(SIGKILL); }
  pid_t pid() const { return pid_; }
  // The caller reaped the child with waitpid: remember how it ended.
  void forget(int status) {
    pid_ = -1;
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  int exit_code() const { return exit_code_; }
  void kill_and_reap(int sig) {
    if (pid_ <= 0) return;
    ::kill(pid_, sig);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  // @return the exit code, or -1 if it did not exit within `limit` (it is then killed).
  int wait_exit(Clock::duration limit) {
    const auto until = Clock::now() + limit;
    while (Clock::now() < until) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(milliseconds{20});
    }
    kill_and_reap(SIGKILL);
    return -1;
  }

 private:
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

std::vector<std::string> probe_args(const std::string& role, const std::string& id, const std::string& peer = "") {
  const std::string vendor = g_options.peer_vendor.empty() ? g_options.vendor : g_options.peer_vendor;
  return {g_options.probe,  "--vendor=" + vendor, "--domain=" + std::to_string(g_options.domain),
          "--role=" + role, "--id=" + id,         "--peer=" + peer};
}

TEST_F(Conformance, AKilledPeerProcessIsReportedLost) {
  if (g_options.vendor == "inproc") GTEST_SKIP() << "inproc has no peer processes (see ClosingABackend...)";
  auto b = open("watcher");
  ASSERT_TRUE(b);
  Child probe(probe_args("state", "victim"));
  ASSERT_GT(probe.pid(), 0);
  std::vector<Incoming> got;
  ASSERT_TRUE(receive_until(
      *b, got,
      [](const auto& in) {
        for (const auto& v : messages<VehicleState>(in)) {
          if (v.id == "victim") return true;
        }
        return false;
      },
      seconds{15}))
      << "the probe's state never arrived";
  probe.kill_and_reap(SIGKILL);
  const auto killed_at = Clock::now();
  got.clear();
  const bool lost = receive_until(
      *b, got,
      [](const std::vector<Incoming>& in) {
        for (const auto& item : in) {
          if (const auto* e = std::get_if<PeerEvent>(&item); e && e->peer == "victim" && !e->alive) return true;
        }
        return false;
      },
      seconds{5});
  const double detected_s = std::chrono::duration<double>(Clock::now() - killed_at).count();
  RecordProperty("peer_loss_detected_s", std::to_string(detected_s));
  // Bound: the 1 s liveliness lease plus scheduling; 3 s is the stated bound (docs/transport.md).
  EXPECT_TRUE(lost) << "no PeerEvent{victim, lost} within 5 s of SIGKILL";
  EXPECT_LT(detected_s, 3.0);
}

TEST_F(Conformance, NegotiationWithAnotherProcessInBothRoles) {
  if (g_options.vendor == "inproc") GTEST_SKIP() << "inproc has no peer processes";
  auto me = open("suite");
  ASSERT_TRUE(me);
  {  // The probe answers: we ask.
    Child responder(probe_args("responder", "peer_f2"));
    ASSERT_GT(responder.pid(), 0);
    std::vector<Incoming> got;
    ASSERT_TRUE(receive_until(
        *me, got, [](const auto& in) { return !messages<VehicleState>(in).empty(); }, seconds{15}));
    MergeRequest r;
    r.request_id = 1;
    r.from = "suite";
    r.to = "peer_f2";
    r.target_lane = 2;
    r.sent_at = now();
    RequesterSession session(r, seconds{3});
    // A request written before the peer's reader has matched is lost (volatile topic): the requester repeats it
    // every 0.5 s within the window, and the responder answers a duplicate alike (docs/protocol.md).
    auto last_sent = Clock::now() - seconds{1};
    got.clear();
    receive_until(
        *me, got,
        [&](const auto& in) {
          if (Clock::now() - last_sent >= milliseconds{500}) {
            EXPECT_EQ(me->publish(r, now()), Status::ok);
            last_sent = Clock::now();
          }
          for (const auto& resp : messages<MergeResponse>(in)) session.on_response(resp, now());
          return session.ended();
        },
        seconds{3});
    ASSERT_TRUE(session.ended()) << "no answer within the 3 s window";
    EXPECT_EQ(*session.end(), SessionEnd::consented);
  }
  {  // The probe asks: we answer.
    Child requester(probe_args("requester", "peer_ego", "suite"));
    ASSERT_GT(requester.pid(), 0);
    std::vector<Incoming> got;
    bool answered = false;
    receive_until(
        *me, got,
        [&](const auto& in) {
          answered = false;  // answer every copy of the request: the probe repeats it until it hears us
          for (const auto& req : messages<MergeRequest>(in)) {
            if (req.to != "suite") continue;
            MergeResponse yes;
            yes.request_id = req.request_id;
            yes.from = "suite";
            yes.to = req.from;
            yes.decision = Decision::consent;
            yes.sent_at = now();
            answered = me->publish(yes, now()) == Status::ok || answered;
          }
          int status = 0;
          return ::waitpid(requester.pid(), &status, WNOHANG) == requester.pid() ? (requester.forget(status), true)
                                                                                 : false;
        },
        seconds{25});
    EXPECT_EQ(requester.exit_code(), 0) << "the probe did not see its negotiation consented";
  }
}

}  // namespace
}  // namespace row::transport

namespace row::transport {
namespace {

// Vendor files in /dev/shm (Fast DDS's shared-memory segments and locks, Cyclone's iceoryx): none may be left
// behind by the suite, killed probes included.
std::set<std::string> vendor_shm_files() {
  std::set<std::string> out;
  if (DIR* d = ::opendir("/dev/shm")) {
    while (const dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      if (name.find("fastrtps") != std::string::npos || name.find("fast_datasharing") != std::string::npos ||
          name.find("iceoryx") != std::string::npos) {
        out.insert(name);
      }
    }
    ::closedir(d);
  }
  return out;
}

class SharedMemoryIsClean : public ::testing::Environment {
 public:
  void SetUp() override { before_ = vendor_shm_files(); }
  void TearDown() override {
    for (const auto& f : vendor_shm_files()) {
      EXPECT_TRUE(before_.count(f)) << "/dev/shm/" << f << " was left behind";
    }
  }

 private:
  std::set<std::string> before_;
};

}  // namespace
}  // namespace row::transport

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new row::transport::SharedMemoryIsClean);
  using row::transport::g_options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* key) { return a.substr(std::strlen(key)); };
    if (a.rfind("--vendor=", 0) == 0)
      g_options.vendor = value("--vendor=");
    else if (a.rfind("--peer-vendor=", 0) == 0)
      g_options.peer_vendor = value("--peer-vendor=");
    else if (a.rfind("--domain=", 0) == 0)
      g_options.domain = std::stoi(value("--domain="));
    else if (a.rfind("--probe=", 0) == 0)
      g_options.probe = value("--probe=");
  }
  return RUN_ALL_TESTS();
}
