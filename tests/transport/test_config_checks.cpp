// The checks of a BackendConfig that every DDS adapter makes (row/transport/config_checks.hpp): each bound exactly,
// and the first bad field named with the vendor.
#include <gtest/gtest.h>

#include "row/transport/config_checks.hpp"

namespace row::transport {
namespace {

std::string refusal(const BackendConfig& c) {
  const auto e = check_config(c, "v");
  return e ? e->message : std::string();
}

TEST(ConfigChecks, TheDefaultConfigIsUsable) { EXPECT_FALSE(check_config(BackendConfig{}, "v").has_value()); }

TEST(ConfigChecks, DomainIdsZeroTo232) {
  BackendConfig c;
  c.domain_id = 0;
  EXPECT_EQ(refusal(c), "");
  c.domain_id = max_domain_id;
  EXPECT_EQ(refusal(c), "");
  c.domain_id = max_domain_id + 1;
  EXPECT_EQ(refusal(c), "v: domain_id 233 is outside 0..232");
  c.domain_id = -1;
  EXPECT_EQ(refusal(c), "v: domain_id -1 is outside 0..232");
}

TEST(ConfigChecks, MaxInstancesOneToTheLimit) {
  BackendConfig c;
  c.max_instances = 1;
  EXPECT_EQ(refusal(c), "");
  c.max_instances = max_instances_limit;
  EXPECT_EQ(refusal(c), "");
  c.max_instances = max_instances_limit + 1;
  EXPECT_EQ(refusal(c), "v: max_instances must be in 1..1048576");
  c.max_instances = 0;
  EXPECT_EQ(refusal(c), "v: max_instances must be in 1..1048576");
}

TEST(ConfigChecks, ALeaseMustBePositiveAndASubscriptionATopic) {
  BackendConfig c;
  c.liveliness_lease = std::chrono::milliseconds{0};
  EXPECT_EQ(refusal(c), "v: liveliness_lease must be positive");
  c = BackendConfig{};
  c.subscriptions = {Topic::vehicle_state, static_cast<Topic>(topic_count)};
  EXPECT_EQ(refusal(c), "v: a subscription names no topic");
  const auto e = check_config(c, "v");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->status, Status::invalid_argument);
}

}  // namespace
}  // namespace row::transport
