// Road-segment partitions of the vehicle_state topic (row/transport/segments.hpp, BackendConfig::segment_length_m).
//   test_segments [--gtest_filter=...] [--vendor=cyclonedds|fastdds] [--domain=N]
// The Segments*, SegmentPeers* and SegmentTransport* cases need no DDS (ctest runs them as unit tests). The OnDds cases
// open three Transports of --vendor on --domain in this process; ctest runs them once per vendor through
// scripts/netns-run, each with a domain id of its own. Every wait is bounded.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <set>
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
  EXPECT_TRUE(peers.report(5, "car1", true));     // and it may come back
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
  q->push(state_of("car1", 10.0), std::string{"s0.car1"});        // accepted
  q->push(state_of("car_1-x", 10.0), std::string{"s-3.car_1-x"});  // accepted (ids hold no dot: [A-Za-z0-9_-])
  q->push(state_of("car2", 10.0), std::string{"s0.car1"});        // car1's partition, car2's name: refused
  q->push(state_of("car1", 10.0), std::string{"s0"});             // no id at all: refused
  q->push(state_of("car1", 10.0), std::string{"car1"});           // not a segment partition: refused
  q->push(MergeIntent{"car1", 1, 2, now(), true, now()}, std::string{"car1"});    // other topics: as before
  q->push(MergeIntent{"car1", 1, 2, now(), true, now()}, std::string{"s0.car1"});  // ... so this is refused
  std::vector<Incoming> out;
  t.drain(now(), out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(std::get<VehicleState>(std::get<Message>(out[0])).id, "car1");
  EXPECT_EQ(std::get<VehicleState>(std::get<Message>(out[1])).id, "car_1-x");
  EXPECT_TRUE(std::holds_alternative<MergeIntent>(std::get<Message>(out[2])));
  EXPECT_EQ(t.stats().refused[static_cast<std::size_t>(Refusal::wrong_partition)], 4u);
}

// ---- over DDS: three vehicles on a road of 200 m segments ----

constexpr double segment_m = 200.0;

/// One vehicle: its Transport, its position, what it heard.
struct Car {
  std::string id;
  double position_m = 0.0;
  std::unique_ptr<Transport> transport;
  std::uint64_t seq = 0;
  std::set<std::string> heard;               // ids of which a state arrived
  std::map<std::string, bool> alive;         // the last peer event of each id
  std::map<std::string, int> lost_events;    // PeerEvent{id, false} counted per id
};

class OnDds : public ::testing::Test {
 protected:
  void add(const std::string& id, double position_m) {
    BackendConfig c;
    c.domain_id = g_domain;
    c.participant_name = id;
    c.partition = id;  // with the sender check
    c.segment_length_m = segment_m;
    c.liveliness_lease = milliseconds{1000};
    auto made = Transport::open(g_vendor, c);
    if (auto* e = std::get_if<Error>(&made)) {
      ADD_FAILURE() << "open " << g_vendor << ": " << e->message;
      return;
    }
    Car car;
    car.id = id;
    car.position_m = position_m;
    car.transport = std::move(std::get<std::unique_ptr<Transport>>(made));
    cars_.push_back(std::move(car));
  }
  Car& car(const std::string& id) {
    for (auto& c : cars_) {
      if (c.id == id) return c;
    }
    throw std::logic_error("no car " + id);
  }
  /// Every car publishes its state and drains, at 20 Hz, until `done` holds or `limit` passes.
  /// @return whether `done` held.
  bool drive_until(const std::function<bool()>& done, Clock::duration limit) {
    const auto until = Clock::now() + limit;
    std::vector<Incoming> in;
    for (;;) {
      for (auto& c : cars_) {
        VehicleState s = state_of(c.id, c.position_m);
        s.seq = ++c.seq;
        EXPECT_EQ(c.transport->publish(s, now()), Status::ok) << c.id;
      }
      const auto step_end = Clock::now() + milliseconds{50};
      while (Clock::now() < step_end) {
        std::this_thread::sleep_for(milliseconds{10});
        for (auto& c : cars_) {
          in.clear();
          c.transport->drain(now(), in);
          for (const auto& item : in) {
            if (const auto* e = std::get_if<PeerEvent>(&item)) {
              c.alive[e->peer] = e->alive;
              if (!e->alive) ++c.lost_events[e->peer];
            } else if (const auto* s = std::get_if<VehicleState>(&std::get<Message>(item))) {
              c.heard.insert(s->id);
            }
          }
        }
      }
      if (done()) return true;
      if (Clock::now() > until) return false;
    }
  }
  bool hears(const std::string& a, const std::string& b) { return car(a).heard.count(b) > 0; }
  void forget_heard() {
    for (auto& c : cars_) c.heard.clear();
  }

  std::vector<Car> cars_;
};

TEST_F(OnDds, AdjacentSegmentsHearEachOtherTwoApartDoNotAndAMoveBringsThemTogether) {
  add("a", 50.0);   // segment 0
  add("b", 250.0);  // segment 1
  add("c", 450.0);  // segment 2
  ASSERT_EQ(cars_.size(), 3u);

  // Adjacent segments: a-b and b-c hear each other (bounded: discovery on loopback takes well under a second).
  ASSERT_TRUE(drive_until([&] { return hears("a", "b") && hears("b", "a") && hears("b", "c") && hears("c", "b"); },
                          seconds{15}))
      << "a<-b " << hears("a", "b") << " b<-a " << hears("b", "a") << " b<-c " << hears("b", "c") << " c<-b "
      << hears("c", "b");
  // Two segments apart: a and c, matched with b already, never hear each other (a further second of traffic).
  drive_until([] { return false; }, seconds{1});
  EXPECT_FALSE(hears("a", "c"));
  EXPECT_FALSE(hears("c", "a"));
  EXPECT_EQ(car("b").alive["a"], true);
  EXPECT_EQ(car("b").alive["c"], true);

  // c moves next to a (segment 2 -> 1): they hear each other within a bound; b, which reads segments 0-2, hears c
  // throughout and is never told that c was lost (the handover is silent).
  car("c").position_m = 350.0;
  forget_heard();
  ASSERT_TRUE(drive_until([&] { return hears("a", "c") && hears("c", "a"); }, seconds{15}))
      << "a<-c " << hears("a", "c") << " c<-a " << hears("c", "a");
  drive_until([] { return false; }, seconds{3});  // past the Cyclone writer handover (40 samples, 2 s)
  EXPECT_EQ(car("b").lost_events["c"], 0);
  EXPECT_EQ(car("a").lost_events["c"], 0);
  EXPECT_EQ(car("b").alive["c"], true);

  // c drives away to segment 4: out of range of a (0) and b (1), which report it lost within a bound.
  car("c").position_m = 850.0;
  ASSERT_TRUE(drive_until([&] { return car("a").lost_events["c"] == 1 && car("b").lost_events["c"] == 1; },
                          seconds{15}))
      << "a lost c " << car("a").lost_events["c"] << ", b lost c " << car("b").lost_events["c"];
  EXPECT_EQ(car("a").alive["c"], false);
  EXPECT_EQ(car("b").alive["c"], false);
  EXPECT_EQ(car("a").alive["b"], true);  // b never moved: never lost
  EXPECT_EQ(car("b").lost_events["a"], 0);

  for (auto& c : cars_) EXPECT_EQ(c.transport->stats().refused_total(), 0u) << c.id;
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
