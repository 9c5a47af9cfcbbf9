// The QoS table (row/transport/backend.hpp: qos_of, reader_qos_of) and its mapping onto each vendor's QoS objects.
//   test_qos [--gtest_filter=...] [--vendor=cyclonedds|fastdds] [--domain=N]
// The Table*, Cyclone* and FastDds* cases need no network (ctest runs them as unit tests). The OnDds case opens three
// participants of --vendor in this process on --domain (a reliable writer, a best-effort and a reliable state reader);
// ctest runs it once per vendor through scripts/netns-run, each with a domain id of its own. Every wait is bounded.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "row/transport/backend.hpp"
#include "row/transport/transport.hpp"

#ifdef ROW_TEST_CYCLONEDDS
#include "cyclonedds/topic_qos.hpp"
#endif
#ifdef ROW_TEST_FASTDDS
#include "topic_qos.hpp"
#endif

namespace row::transport {
namespace {

std::string g_vendor = "cyclonedds";
int g_domain = 204;

constexpr Topic all_topics[] = {Topic::vehicle_state, Topic::merge_intent, Topic::merge_request, Topic::merge_response,
                                Topic::merge_status,  Topic::clock_tick,   Topic::step_report};

bool same(const TopicQos& a, const TopicQos& b) {
  return a.reliable == b.reliable && a.transient_local == b.transient_local && a.depth == b.depth;
}

// The table as docs/transport.md gives it: reliable, transient-local everywhere; keep-last 4 for the periodic topics
// and the lockstep control, 16 for the negotiation messages.
TEST(Table, WritersAreReliableTransientLocalWithTheDocumentedDepths) {
  struct Row {
    Topic topic;
    std::int32_t depth;
  };
  const Row rows[] = {{Topic::vehicle_state, 4},   {Topic::merge_intent, 4},  {Topic::merge_request, 16},
                      {Topic::merge_response, 16}, {Topic::merge_status, 16}, {Topic::clock_tick, 4},
                      {Topic::step_report, 4}};
  for (const Row& r : rows) {
    const TopicQos q = qos_of(r.topic);
    EXPECT_TRUE(q.reliable) << topic_name(r.topic);
    EXPECT_TRUE(q.transient_local) << topic_name(r.topic);
    EXPECT_EQ(q.depth, r.depth) << topic_name(r.topic);
  }
}

TEST(Table, ReadersByDefaultRequestWhatTheWritersOffer) {
  const BackendConfig config;  // best_effort_state false: lockstep and every existing caller
  EXPECT_FALSE(config.best_effort_state);
  for (const Topic t : all_topics) EXPECT_TRUE(same(reader_qos_of(t, config), qos_of(t))) << topic_name(t);
}

TEST(Table, BestEffortStateChangesTheStateReadersOnly) {
  BackendConfig config;
  config.best_effort_state = true;
  const TopicQos state = reader_qos_of(Topic::vehicle_state, config);
  EXPECT_FALSE(state.reliable);
  EXPECT_FALSE(state.transient_local);
  EXPECT_EQ(state.depth, 1);
  // The writer of the same backend stays reliable and transient-local, so reliable readers elsewhere are served.
  EXPECT_TRUE(same(qos_of(Topic::vehicle_state), {true, true, 4}));
  for (const Topic t : all_topics) {
    if (t == Topic::vehicle_state) continue;
    EXPECT_TRUE(same(reader_qos_of(t, config), qos_of(t))) << topic_name(t);  // negotiation stays reliable
  }
}

#ifdef ROW_TEST_CYCLONEDDS
namespace cdds = cyclonedds;

dds_reliability_kind_t reliability_of(const dds_qos_t* q) {
  dds_reliability_kind_t kind{};
  dds_duration_t blocking = 0;
  EXPECT_TRUE(dds_qget_reliability(q, &kind, &blocking));
  return kind;
}
dds_durability_kind_t durability_of(const dds_qos_t* q) {
  dds_durability_kind_t kind{};
  EXPECT_TRUE(dds_qget_durability(q, &kind));
  return kind;
}
int32_t depth_of(const dds_qos_t* q) {
  dds_history_kind_t kind{};
  int32_t depth = 0;
  EXPECT_TRUE(dds_qget_history(q, &kind, &depth));
  EXPECT_EQ(kind, DDS_HISTORY_KEEP_LAST);
  return depth;
}

TEST(Cyclone, BestEffortStateReadersAndReliableWriters) {
  BackendConfig config;
  config.best_effort_state = true;
  config.partition = "car1";
  const cdds::QosPtr reader = cdds::make_reader_qos(Topic::vehicle_state, config);
  const cdds::QosPtr segment_reader = cdds::make_segment_reader_qos(config, 3);
  const cdds::QosPtr writer = cdds::make_writer_qos(Topic::vehicle_state, config);
  const cdds::QosPtr segment_writer = cdds::make_segment_writer_qos(config, 3);
  const cdds::QosPtr request_reader = cdds::make_reader_qos(Topic::merge_request, config);
  for (const dds_qos_t* q : {reader.get(), segment_reader.get()}) {
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(reliability_of(q), DDS_RELIABILITY_BEST_EFFORT);
    EXPECT_EQ(durability_of(q), DDS_DURABILITY_VOLATILE);
    EXPECT_EQ(depth_of(q), 1);
  }
  for (const dds_qos_t* q : {writer.get(), segment_writer.get(), request_reader.get()}) {
    ASSERT_NE(q, nullptr);
    EXPECT_EQ(reliability_of(q), DDS_RELIABILITY_RELIABLE);
    EXPECT_EQ(durability_of(q), DDS_DURABILITY_TRANSIENT_LOCAL);
  }
  EXPECT_EQ(depth_of(writer.get()), 4);
  EXPECT_EQ(depth_of(request_reader.get()), 16);
}

TEST(Cyclone, DefaultStateReadersAreReliable) {
  const BackendConfig config;
  const cdds::QosPtr reader = cdds::make_reader_qos(Topic::vehicle_state, config);
  ASSERT_NE(reader, nullptr);
  EXPECT_EQ(reliability_of(reader.get()), DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(durability_of(reader.get()), DDS_DURABILITY_TRANSIENT_LOCAL);
  EXPECT_EQ(depth_of(reader.get()), 4);
}
#endif

#ifdef ROW_TEST_FASTDDS
namespace fdds = eprosima::fastdds::dds;

TEST(FastDds, BestEffortStateReadersAndReliableWriters) {
  BackendConfig config;
  config.best_effort_state = true;
  const fdds::DataReaderQos reader = fastdds::reader_qos(Topic::vehicle_state, config);
  EXPECT_EQ(reader.reliability().kind, fdds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(reader.durability().kind, fdds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(reader.history().depth, 1);
  EXPECT_EQ(reader.resource_limits().max_samples_per_instance, 1);
  EXPECT_EQ(reader.liveliness().kind, fdds::AUTOMATIC_LIVELINESS_QOS);  // still tracks peers' liveliness
  const fdds::DataWriterQos writer = fastdds::writer_qos(Topic::vehicle_state, config);
  EXPECT_EQ(writer.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(writer.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  const fdds::DataReaderQos request = fastdds::reader_qos(Topic::merge_request, config);
  EXPECT_EQ(request.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(request.history().depth, 16);
}

TEST(FastDds, DefaultStateReadersAreReliable) {
  const fdds::DataReaderQos reader = fastdds::reader_qos(Topic::vehicle_state, BackendConfig{});
  EXPECT_EQ(reader.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(reader.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(reader.history().depth, 4);
}
#endif

// Over DDS: a best-effort state reader matches a reliable writer, and so does a reliable reader next to it (the
// lockstep vehicle, the referee, the recorder of a mixed fleet); the best-effort one still gets negotiation messages
// reliably. Three participants of one vendor in this process.
using Clock = std::chrono::steady_clock;
Time now() { return std::chrono::duration_cast<Time>(Clock::now().time_since_epoch()); }

std::unique_ptr<Transport> open(const std::string& name, bool best_effort_state) {
  BackendConfig c;
  c.domain_id = g_domain;
  c.participant_name = name;
  c.best_effort_state = best_effort_state;
  auto made = Transport::open(g_vendor, c);
  if (auto* e = std::get_if<Error>(&made)) {
    ADD_FAILURE() << "open " << g_vendor << ": " << e->message;
    return nullptr;
  }
  return std::move(std::get<std::unique_ptr<Transport>>(made));
}

struct Heard {
  std::vector<std::uint64_t> state_seqs;
  int requests = 0;
  void take(Transport& t) {
    std::vector<Incoming> in;
    t.drain(now(), in);
    for (const auto& item : in) {
      const auto* m = std::get_if<Message>(&item);
      if (m == nullptr) continue;
      if (const auto* s = std::get_if<VehicleState>(m)) state_seqs.push_back(s->seq);
      if (std::get_if<MergeRequest>(m) != nullptr) ++requests;
    }
  }
};

TEST(OnDds, BestEffortStateReaderHearsReliableWriterBesideAReliableReader) {
  auto writer = open("w", false);
  auto best_effort = open("be", true);
  auto reliable = open("rel", false);
  ASSERT_TRUE(writer && best_effort && reliable);
  Heard be, rel;
  VehicleState s;
  s.id = "w";
  s.lane = 1;
  s.target_lane = 1;
  s.speed_mps = 20.0;
  // 20 Hz for at most 15 s (discovery on a loaded host), until both have heard 20 states after they first heard one.
  const auto until = Clock::now() + std::chrono::seconds{15};
  auto enough = [](const Heard& h) { return h.state_seqs.size() >= 20; };
  while ((!enough(be) || !enough(rel)) && Clock::now() < until) {
    ++s.seq;
    s.stamp = now();
    ASSERT_EQ(writer->publish(s, s.stamp), Status::ok);
    std::this_thread::sleep_for(std::chrono::milliseconds{50});
    be.take(*best_effort);
    rel.take(*reliable);
  }
  EXPECT_TRUE(enough(be)) << "best-effort reader heard " << be.state_seqs.size() << " states";
  EXPECT_TRUE(enough(rel)) << "reliable reader heard " << rel.state_seqs.size() << " states";
  for (std::size_t i = 1; i < be.state_seqs.size(); ++i) EXPECT_LT(be.state_seqs[i - 1], be.state_seqs[i]);

  MergeRequest r;
  r.from = "w";
  r.to = "be";
  r.request_id = 1;
  r.target_lane = 2;
  r.gap_m = 30.0;
  r.sent_at = now();
  ASSERT_EQ(writer->publish(r, r.sent_at), Status::ok);
  const auto request_until = Clock::now() + std::chrono::seconds{10};
  while (be.requests == 0 && Clock::now() < request_until) {
    best_effort->wait_for(std::chrono::milliseconds{20});
    be.take(*best_effort);
  }
  EXPECT_EQ(be.requests, 1);
}

}  // namespace
}  // namespace row::transport

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--vendor=", 9) == 0) row::transport::g_vendor = argv[i] + 9;
    if (std::strncmp(argv[i], "--domain=", 9) == 0) row::transport::g_domain = std::atoi(argv[i] + 9);
  }
  return RUN_ALL_TESTS();
}
