// IncomingQueue and its wake filter (include/row/transport/backend.hpp), and Transport's wake_on_negotiation_for.
// No DDS: the queue is driven from the test's threads; every wait is bounded.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "row/transport/backend.hpp"
#include "row/transport/transport.hpp"

namespace row::transport {
namespace {

using std::chrono::milliseconds;

MergeRequest request_to(const char* to) {
  MergeRequest r;
  r.from = "ego";
  r.to = to;
  r.request_id = 1;
  return r;
}

MergeResponse response_to(const char* to) {
  MergeResponse a;
  a.from = "f2";
  a.to = to;
  a.request_id = 1;
  return a;
}

VehicleState state_of(const char* id) {
  VehicleState s;
  s.id = id;
  return s;
}

TEST(IncomingQueue, WithoutFilterEveryItemEndsTheWait) {
  IncomingQueue q;
  q.push(Message{state_of("bg0")});
  EXPECT_TRUE(q.wait_for(milliseconds{0}));
  std::vector<Incoming> out;
  q.take(out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FALSE(q.wait_for(milliseconds{0}));
}

TEST(IncomingQueue, FilteredItemsAreQueuedButDoNotEndTheWait) {
  IncomingQueue q;
  q.set_wake_filter([](const Incoming& i) {
    const auto* m = std::get_if<Message>(&i);
    return m != nullptr && std::holds_alternative<MergeRequest>(*m);
  });
  q.push(Message{state_of("bg0")});
  q.push(PeerEvent{"bg0", true});
  // A waiter is not woken by them: the wait runs its whole (short) timeout, and says items are queued.
  const auto before = std::chrono::steady_clock::now();
  EXPECT_TRUE(q.wait_for(milliseconds{30}));
  EXPECT_GE(std::chrono::steady_clock::now() - before, milliseconds{30});
  q.push(Message{request_to("f2")});
  EXPECT_TRUE(q.wait_for(milliseconds{0}));
  // Every item comes out, waking or not, in arrival order.
  std::vector<Incoming> out;
  q.take(out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<VehicleState>(std::get<Message>(out[0])));
  EXPECT_TRUE(std::holds_alternative<PeerEvent>(out[1]));
  EXPECT_TRUE(std::holds_alternative<MergeRequest>(std::get<Message>(out[2])));
}

TEST(IncomingQueue, TakeClearsThePendingWake) {
  IncomingQueue q;
  q.push(Message{request_to("f2")});
  std::vector<Received> out;
  q.take(out);
  q.set_wake_filter([](const Incoming&) { return false; });
  q.push(Message{request_to("f2")});
  // Queued, not waking: the wait times out (at once here) and reports the queued item.
  EXPECT_TRUE(q.wait_for(milliseconds{0}));
  const auto before = std::chrono::steady_clock::now();
  EXPECT_TRUE(q.wait_for(milliseconds{20}));
  EXPECT_GE(std::chrono::steady_clock::now() - before, milliseconds{20});
}

TEST(IncomingQueue, AWakingPushFromAnotherThreadEndsAWait) {
  IncomingQueue q;
  q.set_wake_filter(wake_on_negotiation_for("ego"));
  std::thread pusher([&q] {
    q.push(Message{state_of("bg0")});
    q.push(Message{response_to("ego")});
  });
  // Bounded: the wait ends when the response is queued (10 s is only the bound if the push never came).
  bool woke = false;
  const auto bound = std::chrono::steady_clock::now() + std::chrono::seconds{10};
  std::vector<Incoming> out;
  while (std::chrono::steady_clock::now() < bound && out.size() < 2) {
    woke = q.wait_for(std::chrono::seconds{10});
    q.take(out);
  }
  pusher.join();
  EXPECT_TRUE(woke);
  ASSERT_EQ(out.size(), 2u);
}

TEST(IncomingQueue, InterruptEndsAWaitWhateverTheFilter) {
  IncomingQueue q;
  q.set_wake_filter([](const Incoming&) { return false; });
  std::thread interrupter([&q] { q.interrupt(); });
  EXPECT_FALSE(q.wait_for(std::chrono::seconds{10}));  // returns on interrupt, well before the bound
  interrupter.join();
}

TEST(WakeOnNegotiationFor, PassesOnlyRequestsAndResponsesAddressedToSelf) {
  const auto wake = wake_on_negotiation_for("f2");
  EXPECT_TRUE(wake(Message{request_to("f2")}));
  EXPECT_FALSE(wake(Message{request_to("f3")}));
  EXPECT_TRUE(wake(Message{response_to("f2")}));
  EXPECT_FALSE(wake(Message{response_to("ego")}));
  EXPECT_FALSE(wake(Message{state_of("f2")}));
  EXPECT_FALSE(wake(Message{MergeStatus{}}));
  EXPECT_FALSE(wake(Message{ClockTick{}}));
  EXPECT_FALSE(wake(PeerEvent{"f2", true}));
}

}  // namespace
}  // namespace row::transport
