// Road-segment partitions of the vehicle_state topic (row/transport/segments.hpp, BackendConfig::segment_length_m).
//   test_segments [--gtest_filter=...] [--vendor=cyclonedds|fastdds] [--domain=N]
// The Segments*, SegmentPeers* and SegmentTransport* cases need no DDS (ctest runs them as unit tests). The OnDds case
// runs three vehicle processes (children of this one) of --vendor on --domain; ctest runs it once per vendor through
// scripts/netns-run, each with a domain id of its own. Every wait is bounded; every child is killed by its pid and
// reaped.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "row/transport/segments.hpp"
#include "row/transport/transport.hpp"

namespace row::transport {
namespace {

std::string g_vendor = "cyclonedds";
int g_domain = 201;

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;
using std::chrono::seconds;

Time now() { return std::chrono::duration_cast<Time>(Clock::now().time_since_epoch()); }

// ---- the arithmetic and the names ----

TEST(Segments, SegmentOfIsTheFloorOfPositionOverLength) {
  EXPECT_EQ(segment_of(0.0, 200.0), 0);
  EXPECT_EQ(segment_of(199.999, 200.0), 0);
  EXPECT_EQ(segment_of(200.0, 200.0), 1);
  EXPECT_EQ(segment_of(450.0, 200.0), 2);
  EXPECT_EQ(segment_of(-0.001, 200.0), -1);
  EXPECT_EQ(segment_of(-200.0, 200.0), -1);
  EXPECT_EQ(segment_of(-200.001, 200.0), -2);
}

TEST(Segments, SegmentOfSaturatesAndRefusesNonsense) {
  EXPECT_EQ(segment_of(std::nan(""), 200.0), 0);
  EXPECT_EQ(segment_of(std::numeric_limits<double>::infinity(), 200.0), 0);
  EXPECT_EQ(segment_of(100.0, 0.0), 0);
  EXPECT_EQ(segment_of(100.0, -5.0), 0);
  EXPECT_EQ(segment_of(1e300, 1.0), std::numeric_limits<std::int32_t>::max() - 1);
  EXPECT_EQ(segment_of(-1e300, 1.0), std::numeric_limits<std::int32_t>::min() + 1);
  const auto top = segments_read(std::numeric_limits<std::int32_t>::max());  // no overflow at the ends
  EXPECT_EQ(top[2], std::numeric_limits<std::int32_t>::max());
}

TEST(Segments, AVehicleReadsItsOwnAndTheAdjacentSegments) {
  const auto read = segments_read(4);
  EXPECT_EQ(read[0], 3);
  EXPECT_EQ(read[1], 4);
  EXPECT_EQ(read[2], 5);
  EXPECT_TRUE(reads_segment(4, 3));
  EXPECT_TRUE(reads_segment(4, 4));
  EXPECT_TRUE(reads_segment(4, 5));
  EXPECT_FALSE(reads_segment(4, 6));
  EXPECT_FALSE(reads_segment(4, 2));
  EXPECT_FALSE(reads_segment(std::numeric_limits<std::int32_t>::max(), std::numeric_limits<std::int32_t>::min()));
}

TEST(Segments, PartitionNames) {
  EXPECT_EQ(segment_writer_partition(3, "car1"), "s3.car1");
  EXPECT_EQ(segment_writer_partition(-2, "car1"), "s-2.car1");
  EXPECT_EQ(segment_writer_partition(3, ""), "s3");
  const auto read = segment_reader_partitions(-1);
  EXPECT_EQ(read[0], "s-1");
  EXPECT_EQ(read[1], "s-1.*");
}

TEST(Segments, TheSenderIsWhatFollowsTheFirstDot) {
  EXPECT_EQ(sender_of_segment_partition("s3.car1"), "car1");
  EXPECT_EQ(sender_of_segment_partition("s-12.car.1"), "car.1");
  EXPECT_EQ(sender_of_segment_partition("s3"), "");
  EXPECT_EQ(sender_of_segment_partition(""), "");
  EXPECT_EQ(sender_of_segment_partition("s3."), "");
}

// ---- the aggregation of per-segment peer events ----

std::vector<PeerEvent> events(IncomingQueue& q) {
  std::vector<Incoming> items;
  q.take(items);
  std::vector<PeerEvent> out;
  for (auto& item : items) {
    if (auto* e = std::get_if<PeerEvent>(&item)) out.push_back(*e);
  }
  return out;
}

TEST(SegmentPeers, APeerHeardInTwoSegmentsIsAnnouncedOnce) {
  auto q = std::make_shared<IncomingQueue>();
  SegmentPeers peers{q};
  EXPECT_TRUE(peers.report(3, "car1", true));
  EXPECT_FALSE(peers.report(4, "car1", true));
  const auto e = events(*q);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].peer, "car1");
  EXPECT_TRUE(e[0].alive);
}

TEST(SegmentPeers, HandoverIsSilentAndTheLastSegmentReportsTheLoss) {
  auto q = std::make_shared<IncomingQueue>();
  SegmentPeers peers{q};
  peers.report(3, "car1", true);
  peers.report(4, "car1", true);  // its new writer, in segment 4
  (void)events(*q);
  EXPECT_FALSE(peers.report(3, "car1", false));  // the old writer in segment 3 is gone: still heard in 4
  EXPECT_TRUE(events(*q).empty());
  EXPECT_TRUE(peers.alive("car1"));
  EXPECT_TRUE(peers.report(4, "car1", false));  // gone from every segment read
  const auto e = events(*q);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_FALSE(e[0].alive);
  EXPECT_FALSE(peers.alive("car1"));
  EXPECT_FALSE(peers.report(4, "car1", false));  // nothing to lose twice
  EXPECT_TRUE(peers.report(5, "car1", true));    // and it may come back
}

TEST(SegmentPeers, ALossFromASegmentThatNeverHadThePeerIsIgnored) {
  auto q = std::make_shared<IncomingQueue>();
  SegmentPeers peers{q};
  peers.report(3, "car1", true);
  (void)events(*q);
  EXPECT_FALSE(peers.report(7, "car1", false));
  EXPECT_FALSE(peers.report(3, "car2", false));
  EXPECT_TRUE(events(*q).empty());
  EXPECT_TRUE(peers.alive("car1"));
}

TEST(SegmentPeers, DroppingASegmentLosesThePeersHeardOnlyThere) {
  auto q = std::make_shared<IncomingQueue>();
  SegmentPeers peers{q};
  peers.report(2, "b", true);
  peers.report(2, "a", true);
  peers.report(2, "c", true);
  peers.report(3, "c", true);
  peers.report(3, "d", true);
  (void)events(*q);
  EXPECT_EQ(peers.drop_segment(2), 2u);
  const auto e = events(*q);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].peer, "a");
  EXPECT_EQ(e[1].peer, "b");
  EXPECT_FALSE(e[0].alive);
  EXPECT_FALSE(e[1].alive);
  EXPECT_TRUE(peers.alive("c"));
  EXPECT_TRUE(peers.alive("d"));
  EXPECT_EQ(peers.drop_segment(2), 0u);
}

// ---- SegmentHandover: when the writer of a segment left is deleted ----

TEST(SegmentHandover, TheWriterLeftIsDeletedAtTheFortiethWriteInTheNewSegmentNotBefore) {
  SegmentHandover h;
  EXPECT_FALSE(h.current().has_value());
  EXPECT_TRUE(h.move_needed(3));
  h.moved_to(3);
  EXPECT_TRUE(h.wrote().empty());  // the first segment leaves nothing behind
  h.moved_to(4);
  EXPECT_EQ(h.current(), 4);
  for (int i = 1; i < SegmentHandover::handover_writes; ++i) EXPECT_TRUE(h.wrote().empty()) << "write " << i;
  EXPECT_EQ(h.wrote(), std::vector<std::int32_t>{3});  // write 40
  EXPECT_TRUE(h.wrote().empty());
}

TEST(SegmentHandover, BackIntoASegmentBeingLeftItsWriterIsCurrentAgain) {
  SegmentHandover h;
  h.moved_to(3);
  h.moved_to(4);
  for (int i = 0; i < 10; ++i) (void)h.wrote();
  h.moved_to(3);  // back: 3 is current, 4 retires from now
  for (int i = 1; i < SegmentHandover::handover_writes; ++i) EXPECT_TRUE(h.wrote().empty()) << "write " << i;
  EXPECT_EQ(h.wrote(), std::vector<std::int32_t>{4});
}

TEST(SegmentHandover, TwoSegmentsLeftRetireInSegmentOrder) {
  SegmentHandover h;
  h.moved_to(5);
  h.moved_to(4);
  h.moved_to(3);  // 5 and 4 both retire, 40 writes from their own move
  for (int i = 1; i < SegmentHandover::handover_writes; ++i) EXPECT_TRUE(h.wrote().empty());
  EXPECT_EQ(h.wrote(), (std::vector<std::int32_t>{4, 5}));
}

TEST(SegmentHandover, AMoveWhoseReadersFailedIsNeededAgain) {
  SegmentHandover h;
  h.moved_to(2);
  h.readers_begin();
  EXPECT_TRUE(h.move_needed(2));  // a reader was not made: the next move to 2 retries it
  h.readers_done();
  EXPECT_FALSE(h.move_needed(2));
  EXPECT_TRUE(h.move_needed(1));
}

// ---- Transport: the move on publish and the sender check of segment partitions (a scripted backend) ----

class ScriptedBackend final : public Backend {
 public:
  explicit ScriptedBackend(std::vector<std::int32_t>& moves) : moves_{moves} {}
  Status write(const Message&) override { return Status::ok; }
  const char* vendor() const noexcept override { return "scripted"; }
  Status move_to_segment(std::int32_t k) override {
    moves_.push_back(k);
    return Status::ok;
  }

 private:
  std::vector<std::int32_t>& moves_;
};

VehicleState state_of(const std::string& id, double position_m) {
  VehicleState s;
  s.id = id;
  s.stamp = now();
  s.position_m = position_m;
  s.lane = 1;
  s.target_lane = 1;
  s.speed_mps = 20.0;
  return s;
}

TEST(SegmentTransport, PublishMovesTheBackendWhenTheSegmentChanges) {
  std::vector<std::int32_t> moves;
  auto q = std::make_shared<IncomingQueue>();
  Transport t{std::make_unique<ScriptedBackend>(moves), q, {}, 200.0};
  EXPECT_FALSE(t.segment().has_value());
  ASSERT_EQ(t.publish(state_of("car1", 10.0), now()), Status::ok);
  ASSERT_EQ(t.publish(state_of("car1", 150.0), now()), Status::ok);
  ASSERT_EQ(t.publish(state_of("car1", 210.0), now()), Status::ok);
  ASSERT_EQ(t.publish(state_of("car1", 399.0), now()), Status::ok);
  ASSERT_EQ(t.publish(state_of("car1", 190.0), now()), Status::ok);
  ASSERT_EQ(t.publish(MergeIntent{"car1", 1, 2, now(), true, now()}, now()), Status::ok);
  EXPECT_EQ(moves, (std::vector<std::int32_t>{0, 1, 0}));
  EXPECT_EQ(t.segment(), std::optional<std::int32_t>{0});
}

TEST(SegmentTransport, NoMovesWhenSegmentsAreOff) {
  std::vector<std::int32_t> moves;
  auto q = std::make_shared<IncomingQueue>();
  Transport t{std::make_unique<ScriptedBackend>(moves), q};
  ASSERT_EQ(t.publish(state_of("car1", 10.0), now()), Status::ok);
  ASSERT_EQ(t.publish(state_of("car1", 1000.0), now()), Status::ok);
  EXPECT_TRUE(moves.empty());
  EXPECT_FALSE(t.segment().has_value());
}

TEST(SegmentTransport, TheSenderCheckReadsTheIdAfterTheFirstDot) {
  std::vector<std::int32_t> moves;
  auto q = std::make_shared<IncomingQueue>();
  Transport t{std::make_unique<ScriptedBackend>(moves), q, {}, 200.0};
  q->push(state_of("car1", 10.0), std::string{"s0.car1"});         // accepted
  q->push(state_of("car_1-x", 10.0), std::string{"s-3.car_1-x"});  // accepted (ids hold no dot: [A-Za-z0-9_-])
  q->push(state_of("car2", 10.0), std::string{"s0.car1"});         // car1's partition, car2's name: refused
  q->push(state_of("car1", 10.0), std::string{"s0"});              // no id at all: refused
  q->push(state_of("car1", 10.0), std::string{"car1"});            // not a segment partition: refused
  q->push(MergeIntent{"car1", 1, 2, now(), true, now()}, std::string{"car1"});     // other topics: as before
  q->push(MergeIntent{"car1", 1, 2, now(), true, now()}, std::string{"s0.car1"});  // ... so this is refused
  std::vector<Incoming> out;
  t.drain(now(), out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(std::get<VehicleState>(std::get<Message>(out[0])).id, "car1");
  EXPECT_EQ(std::get<VehicleState>(std::get<Message>(out[1])).id, "car_1-x");
  EXPECT_TRUE(std::holds_alternative<MergeIntent>(std::get<Message>(out[2])));
  EXPECT_EQ(t.stats().refused[static_cast<std::size_t>(Refusal::wrong_partition)], 4u);
}

// ---- over DDS: three vehicle processes on a road of 200 m segments ----
//
// Each vehicle is a child process of its own (fork, before this process touches DDS): Fast DDS 2.9 deadlocks in
// its intraprocess liveliness delivery (WLP, on the event threads) with three participants in one process, and
// separate processes are what a fleet is. A child publishes its state at 20 Hz, and reports on a pipe what it hears:
// "heard <id>" (the first state of <id> since the last "forget"), "alive <id>", "lost <id>" (peer events) and, at
// "quit", "refused <n>". The parent sends "pos <m>", "forget" and "quit" on another pipe.

constexpr double segment_m = 200.0;
constexpr int child_limit_s = 80;  // a child ends by itself after this, whatever the parent does

/// The child: one vehicle. Never returns.
[[noreturn]] void run_vehicle(const std::string& id, double position_m, int commands, int reports) {
  auto say = [reports](const std::string& line) {
    const std::string l = line + "\n";
    (void)!::write(reports, l.data(), l.size());
  };
  BackendConfig c;
  c.domain_id = g_domain;
  c.participant_name = id;
  c.partition = id;  // with the sender check
  c.segment_length_m = segment_m;
  auto made = Transport::open(g_vendor, c);
  if (auto* e = std::get_if<Error>(&made)) {
    say("error " + e->message);
    ::_exit(2);
  }
  auto& t = *std::get<std::unique_ptr<Transport>>(made);
  ::fcntl(commands, F_SETFL, ::fcntl(commands, F_GETFL) | O_NONBLOCK);
  std::set<std::string> heard;
  std::string pending;
  std::vector<Incoming> in;
  std::uint64_t seq = 0;
  const auto end = Clock::now() + seconds{child_limit_s};
  while (Clock::now() < end) {
    char buf[256];
    const ssize_t n = ::read(commands, buf, sizeof buf);
    if (n == 0) break;  // the parent is gone
    if (n > 0) pending.append(buf, static_cast<std::size_t>(n));
    for (std::size_t nl; (nl = pending.find('\n')) != std::string::npos;) {
      const std::string cmd = pending.substr(0, nl);
      pending.erase(0, nl + 1);
      if (cmd.rfind("pos ", 0) == 0) position_m = std::atof(cmd.c_str() + 4);
      if (cmd == "forget") heard.clear();
      if (cmd == "quit") {
        say("refused " + std::to_string(t.stats().refused_total()));
        ::_exit(0);
      }
    }
    VehicleState s = state_of(id, position_m);
    s.seq = ++seq;
    if (const Status st = t.publish(s, now()); st != Status::ok) say(std::string{"publish "} + to_string(st));
    const auto step_end = Clock::now() + milliseconds{50};
    while (Clock::now() < step_end) {
      t.wait_for(milliseconds{10});
      in.clear();
      t.drain(now(), in);
      for (const auto& item : in) {
        if (const auto* e = std::get_if<PeerEvent>(&item)) {
          say((e->alive ? "alive " : "lost ") + e->peer);
        } else if (const auto* v = std::get_if<VehicleState>(&std::get<Message>(item))) {
          if (heard.insert(v->id).second) say("heard " + v->id);
        }
      }
    }
  }
  ::_exit(3);
}

/// The parent's view of one vehicle process.
struct Car {
  std::string id;
  pid_t pid = -1;
  int commands = -1;  // write end
  int reports = -1;   // read end
  std::string pending;
  std::set<std::string> heard;
  std::map<std::string, bool> alive;       // the last peer event of each id
  std::map<std::string, int> lost_events;  // PeerEvent{id, false} counted per id
  std::vector<std::string> problems;       // "error ...", "publish ..." lines
  std::optional<std::uint64_t> refused;
};

class OnDds : public ::testing::Test {
 protected:
  void TearDown() override {
    for (auto& c : cars_) {
      if (c.pid > 0) {
        ::kill(c.pid, SIGKILL);
        ::waitpid(c.pid, nullptr, 0);
      }
      if (c.commands >= 0) ::close(c.commands);
      if (c.reports >= 0) ::close(c.reports);
    }
  }
  void add(const std::string& id, double position_m) {
    int to_child[2];
    int from_child[2];
    ASSERT_EQ(::pipe(to_child), 0);
    ASSERT_EQ(::pipe(from_child), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(to_child[1]);
      ::close(from_child[0]);
      for (auto& c : cars_) {
        ::close(c.commands);
        ::close(c.reports);
      }
      run_vehicle(id, position_m, to_child[0], from_child[1]);
    }
    ::close(to_child[0]);
    ::close(from_child[1]);
    Car car;
    car.id = id;
    car.pid = pid;
    car.commands = to_child[1];
    car.reports = from_child[0];
    cars_.push_back(std::move(car));
  }
  Car& car(const std::string& id) {
    for (auto& c : cars_) {
      if (c.id == id) return c;
    }
    throw std::logic_error("no car " + id);
  }
  void tell(const std::string& id, const std::string& command) {
    const std::string line = command + "\n";
    ASSERT_EQ(::write(car(id).commands, line.data(), line.size()), static_cast<ssize_t>(line.size()));
  }
  /// Reads what the children report until `done` holds or `limit` passes. @return whether `done` held.
  bool watch_until(const std::function<bool()>& done, Clock::duration limit) {
    const auto until = Clock::now() + limit;
    for (;;) {
      if (done()) return true;
      const auto left = std::chrono::duration_cast<milliseconds>(until - Clock::now()).count();
      if (left <= 0) return false;
      std::vector<pollfd> fds;
      for (auto& c : cars_) fds.push_back(pollfd{c.reports, POLLIN, 0});
      if (::poll(fds.data(), fds.size(), static_cast<int>(std::min<long long>(left, 100))) <= 0) continue;
      for (std::size_t i = 0; i < cars_.size(); ++i) {
        if ((fds[i].revents & (POLLIN | POLLHUP)) == 0) continue;
        char buf[512];
        const ssize_t n = ::read(cars_[i].reports, buf, sizeof buf);
        if (n <= 0) continue;
        cars_[i].pending.append(buf, static_cast<std::size_t>(n));
        parse(cars_[i]);
      }
    }
  }
  static void parse(Car& c) {
    for (std::size_t nl; (nl = c.pending.find('\n')) != std::string::npos;) {
      const std::string line = c.pending.substr(0, nl);
      c.pending.erase(0, nl + 1);
      if (std::getenv("ROW_TEST_VERBOSE") != nullptr) {
        std::fprintf(stderr, "%.3f %s: %s\n", std::chrono::duration<double>(Clock::now().time_since_epoch()).count(),
                     c.id.c_str(), line.c_str());
      }
      const std::size_t sp = line.find(' ');
      const std::string what = line.substr(0, sp);
      const std::string rest = sp == std::string::npos ? std::string{} : line.substr(sp + 1);
      if (what == "heard") {
        c.heard.insert(rest);
      } else if (what == "alive") {
        c.alive[rest] = true;
      } else if (what == "lost") {
        c.alive[rest] = false;
        ++c.lost_events[rest];
      } else if (what == "refused") {
        c.refused = std::strtoull(rest.c_str(), nullptr, 10);
      } else {
        c.problems.push_back(line);
      }
    }
  }
  bool hears(const std::string& a, const std::string& b) { return car(a).heard.count(b) > 0; }

  std::vector<Car> cars_;
};

TEST_F(OnDds, AdjacentSegmentsHearEachOtherTwoApartDoNotAndAMoveBringsThemTogether) {
  add("a", 50.0);   // segment 0
  add("b", 250.0);  // segment 1
  add("c", 450.0);  // segment 2
  ASSERT_EQ(cars_.size(), 3u);

  // Adjacent segments: a-b and b-c hear each other (bounded: discovery on loopback takes about a second).
  ASSERT_TRUE(watch_until([&] { return hears("a", "b") && hears("b", "a") && hears("b", "c") && hears("c", "b"); },
                          seconds{20}))
      << "a<-b " << hears("a", "b") << " b<-a " << hears("b", "a") << " b<-c " << hears("b", "c") << " c<-b "
      << hears("c", "b");
  // Two segments apart: a and c, matched with b already, do not hear each other (a further second of traffic).
  watch_until([] { return false; }, seconds{1});
  EXPECT_FALSE(hears("a", "c"));
  EXPECT_FALSE(hears("c", "a"));
  EXPECT_TRUE(car("b").alive["a"]);
  EXPECT_TRUE(car("b").alive["c"]);

  // c moves next to a (segment 2 -> 1): they hear each other within a bound; b, which reads segments 0-2, hears c
  // throughout and is never told that c was lost (the handover is silent).
  if (std::getenv("ROW_TEST_VERBOSE") != nullptr) std::fprintf(stderr, "c moves to 350\n");
  tell("c", "pos 350");
  tell("a", "forget");
  tell("c", "forget");
  ASSERT_TRUE(watch_until([&] { return hears("a", "c") && hears("c", "a"); }, seconds{20}))
      << "a<-c " << hears("a", "c") << " c<-a " << hears("c", "a");
  watch_until([] { return false; }, seconds{3});  // past the handover (the old writer goes 40 samples, 2 s, later)
  EXPECT_EQ(car("b").lost_events["c"], 0);
  EXPECT_EQ(car("a").lost_events["c"], 0);
  EXPECT_TRUE(car("b").alive["c"]);
  EXPECT_TRUE(car("a").alive["c"]);

  // c drives away to segment 4: out of range of a (0) and b (1), which report it lost within a bound.
  tell("c", "pos 850");
  ASSERT_TRUE(
      watch_until([&] { return car("a").lost_events["c"] == 1 && car("b").lost_events["c"] == 1; }, seconds{20}))
      << "a lost c " << car("a").lost_events["c"] << ", b lost c " << car("b").lost_events["c"];
  watch_until([] { return false; }, seconds{1});
  EXPECT_FALSE(car("a").alive["c"]);
  EXPECT_FALSE(car("b").alive["c"]);
  EXPECT_TRUE(car("a").alive["b"]);  // b never moved: never lost
  EXPECT_EQ(car("b").lost_events["a"], 0);

  // b's process is killed: a, in the adjacent segment, reports it lost within a bound (Fast DDS: the liveliness
  // lease, 1 s; Cyclone DDS: its participant lease, 10 s, docs/transport.md).
  ASSERT_EQ(::kill(car("b").pid, SIGKILL), 0);
  ASSERT_EQ(::waitpid(car("b").pid, nullptr, 0), car("b").pid);
  car("b").pid = -1;
  ASSERT_TRUE(watch_until([&] { return car("a").lost_events["b"] == 1; }, seconds{30})) << "a never lost b";
  ::close(car("b").commands);
  ::close(car("b").reports);
  cars_.erase(cars_.begin() + 1);  // b has nothing more to say

  for (auto& c : cars_) tell(c.id, "quit");
  ASSERT_TRUE(watch_until(
      [&] {
        for (auto& c : cars_) {
          if (!c.refused) return false;
        }
        return true;
      },
      seconds{10}));
  for (auto& c : cars_) {
    EXPECT_EQ(*c.refused, 0u) << c.id;
    EXPECT_TRUE(c.problems.empty()) << c.id << ": " << c.problems.front();
  }
}

}  // namespace
}  // namespace row::transport

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--domain=", 9) == 0) row::transport::g_domain = std::atoi(argv[i] + 9);
    if (std::strncmp(argv[i], "--vendor=", 9) == 0) row::transport::g_vendor = argv[i] + 9;
  }
  return RUN_ALL_TESTS();
}
