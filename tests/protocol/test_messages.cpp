#include <gtest/gtest.h>

#include "row/protocol/messages.hpp"

namespace row {
namespace {

TEST(Messages, TopicOfFollowsTheVariantOrder) {
  EXPECT_EQ(topic_of(Message{VehicleState{}}), Topic::vehicle_state);
  EXPECT_EQ(topic_of(Message{MergeIntent{}}), Topic::merge_intent);
  EXPECT_EQ(topic_of(Message{MergeRequest{}}), Topic::merge_request);
  EXPECT_EQ(topic_of(Message{MergeResponse{}}), Topic::merge_response);
  EXPECT_EQ(topic_of(Message{MergeStatus{}}), Topic::merge_status);
  EXPECT_EQ(topic_of(Message{ClockTick{}}), Topic::clock_tick);
  EXPECT_EQ(topic_of(Message{StepReport{}}), Topic::step_report);
  EXPECT_EQ(std::variant_size_v<Message>, topic_count);
}

TEST(Messages, TopicNamesAreDistinctAndPrefixed) {
  for (std::size_t i = 0; i < topic_count; ++i) {
    const std::string a = topic_name(static_cast<Topic>(i));
    EXPECT_EQ(a.rfind("row_", 0), 0U) << a;
    for (std::size_t j = i + 1; j < topic_count; ++j) EXPECT_NE(a, topic_name(static_cast<Topic>(j)));
  }
}

TEST(Messages, SenderOfEachMessage) {
  MergeRequest r;
  r.from = "a";
  r.to = "b";
  EXPECT_EQ(sender_of(r), "a");
  MergeResponse s;
  s.from = "b";
  s.to = "a";
  EXPECT_EQ(sender_of(s), "b");
  VehicleState v;
  v.id = "c";
  EXPECT_EQ(sender_of(v), "c");
  EXPECT_EQ(sender_of(ClockTick{}), "");
}

TEST(Messages, EqualityComparesEveryField) {
  VehicleState a;
  a.id = "x";
  VehicleState b = a;
  EXPECT_EQ(a, b);
  b.lateral_progress = 0.5;
  EXPECT_FALSE(a == b);
  MergeResponse r1, r2;
  r2.reason = RejectReason::busy;
  EXPECT_FALSE(r1 == r2);
}

TEST(Messages, EveryEnumValueHasAName) {
  for (int i = 0; i <= static_cast<int>(StatusReason::lane_reached); ++i) {
    EXPECT_STRNE(to_string(static_cast<StatusReason>(i)), "unknown") << i;
  }
  for (int i = 0; i <= static_cast<int>(MergePhase::aborted); ++i) {
    EXPECT_STRNE(to_string(static_cast<MergePhase>(i)), "unknown") << i;
  }
  for (int i = 0; i <= static_cast<int>(RejectReason::bad_request); ++i) {
    EXPECT_STRNE(to_string(static_cast<RejectReason>(i)), "unknown") << i;
  }
}

}  // namespace
}  // namespace row
