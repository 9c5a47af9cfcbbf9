// Lockstep bookkeeping: which step a message belongs to, and an inbox that releases steps whole and in one order.
#include <gtest/gtest.h>

#include "row/fleet/lockstep.hpp"

namespace row::fleet {
namespace {

using std::chrono::milliseconds;
constexpr Duration kStep = milliseconds{100};

VehicleState state(const char* id, Time stamp) {
  VehicleState v;
  v.id = id;
  v.stamp = stamp;
  return v;
}

MergeRequest request(const char* from, Time sent) {
  MergeRequest r;
  r.from = from;
  r.to = "f2";
  r.sent_at = sent;
  return r;
}

TEST(WrittenInStep, StatesCarryTheEndOfTheirStepOthersTheStart) {
  EXPECT_EQ(written_in_step(state("a", Time{0}), kStep), -1);  // the initial state
  EXPECT_EQ(written_in_step(state("a", milliseconds{100}), kStep), 0);
  EXPECT_EQ(written_in_step(state("a", milliseconds{2500}), kStep), 24);
  EXPECT_EQ(written_in_step(request("a", milliseconds{2500}), kStep), 25);
  MergeIntent i;
  i.since = Time{0};
  i.stamp = milliseconds{300};
  EXPECT_EQ(written_in_step(i, kStep), 3);
  MergeStatus s;
  s.stamp = milliseconds{700};
  EXPECT_EQ(written_in_step(s, kStep), 7);
  MergeResponse r;
  r.sent_at = milliseconds{800};
  EXPECT_EQ(written_in_step(r, kStep), 8);
}

TEST(WrittenInStep, OffGridStampsAndControlMessagesBelongToNoStep) {
  EXPECT_FALSE(written_in_step(state("a", milliseconds{150}), kStep));
  EXPECT_FALSE(written_in_step(state("a", milliseconds{100} + std::chrono::nanoseconds{1}), kStep));
  EXPECT_FALSE(written_in_step(ClockTick{}, kStep));
  EXPECT_FALSE(written_in_step(StepReport{}, kStep));
  EXPECT_FALSE(written_in_step(state("a", milliseconds{100}), Duration{0}));
}

TEST(StepInbox, CountsPerStepAndKeepsACopyOnce) {
  StepInbox inbox(kStep);
  EXPECT_TRUE(inbox.add(state("a", milliseconds{100})));
  EXPECT_TRUE(inbox.add(state("a", milliseconds{100})));  // a duplicate (a re-sent sample)
  EXPECT_TRUE(inbox.add(state("b", milliseconds{100})));
  EXPECT_TRUE(inbox.add(request("a", milliseconds{100})));
  EXPECT_FALSE(inbox.add(ClockTick{}));
  EXPECT_EQ(inbox.count(0), 2U);
  EXPECT_EQ(inbox.count(1), 1U);
  EXPECT_EQ(inbox.count(2), 0U);
}

TEST(StepInbox, TakeReturnsOneCanonicalOrderWhateverTheArrivalOrder) {
  StepInbox first(kStep), second(kStep);
  const std::vector<Message> messages{state("b", milliseconds{100}), request("z", Time{0}),
                                      state("a", milliseconds{100}), request("a", Time{0})};
  for (const auto& m : messages) first.add(m);
  for (auto it = messages.rbegin(); it != messages.rend(); ++it) second.add(*it);
  const auto a = first.take(0);
  const auto b = second.take(0);
  ASSERT_EQ(a.size(), 4U);
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), [](const Message& x, const Message& y) {
    return !canonical_less(x, y) && !canonical_less(y, x);
  }));
  // states before requests (topic order), then by sender
  EXPECT_EQ(sender_of(a[0]), "a");
  EXPECT_EQ(topic_of(a[0]), Topic::vehicle_state);
  EXPECT_EQ(topic_of(a[2]), Topic::merge_request);
  EXPECT_EQ(first.count(0), 0U);
}

}  // namespace
}  // namespace row::fleet
