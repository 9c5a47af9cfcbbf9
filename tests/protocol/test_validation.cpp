// Validation at the seam, one rule at a time, at its boundary.
#include <gtest/gtest.h>

#include <limits>

#include "row/protocol/validation.hpp"

namespace row::transport {
namespace {

using std::chrono::seconds;
constexpr Time kNow = seconds{100};
const ValidationLimits kLimits;

VehicleState good() {
  VehicleState v;
  v.id = "car_1-A";
  v.stamp = kNow;
  v.lane = 1;
  v.target_lane = 2;
  v.speed_mps = 20.0;
  return v;
}

TEST(ValidVehicleId, CharactersAndLength) {
  EXPECT_TRUE(valid_vehicle_id("a"));
  EXPECT_TRUE(valid_vehicle_id(std::string(31, 'x')));
  EXPECT_FALSE(valid_vehicle_id(std::string(32, 'x')));
  EXPECT_FALSE(valid_vehicle_id(""));
  EXPECT_FALSE(valid_vehicle_id("a b"));
  EXPECT_FALSE(valid_vehicle_id("a/b"));
  EXPECT_FALSE(valid_vehicle_id(std::string("a\0b", 3)));
}

TEST(Validate, AGoodStatePasses) { EXPECT_FALSE(validate(good(), kNow, kLimits)); }

TEST(Validate, NumbersMustBeFiniteAndPhysical) {
  auto v = good();
  v.speed_mps = std::numeric_limits<double>::infinity();
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::not_finite);
  v = good();
  v.speed_mps = -0.001;
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::out_of_range);
  v.speed_mps = kLimits.max_speed_mps;
  EXPECT_FALSE(validate(v, kNow, kLimits));
  v = good();
  v.lateral_progress = 1.0000001;
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::out_of_range);
  v = good();
  v.accel_mps2 = std::nan("");
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::not_finite);
}

// Version 2's stance (docs/protocol.md 1.5): ids where they belong, each beside what it is for.
VehicleState stance() {
  auto v = good();
  v.negotiates = true;
  v.grant_to = "car1";
  v.grant_request = 3;
  v.echo_to = "car2";
  v.echo_request = 9;
  v.echo_answer = EchoAnswer::reject;
  v.echo_reason = RejectReason::busy;
  return v;
}

TEST(Validate, AWholeStancePasses) { EXPECT_FALSE(validate(stance(), kNow, kLimits)); }

TEST(Validate, AStanceNamesValidIdsNotItself) {
  auto v = stance();
  v.echo_to = "a b";
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::bad_id);
  v = stance();
  v.grant_to = v.id;
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::self_addressed);
}

TEST(Validate, AStanceEnumOutsideItsValuesIsUnknown) {
  auto v = stance();
  v.echo_answer = static_cast<EchoAnswer>(4);
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::unknown_enum);
  v = stance();
  v.echo_reason = static_cast<RejectReason>(5);
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::unknown_enum);
}

TEST(Validate, AStanceThatContradictsItselfIsRefused) {
  auto v = stance();
  v.grant_request = 0;  // a holder without a request
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::bad_stance);
  v = stance();
  v.echo_answer = EchoAnswer::none;  // an echo of nothing
  v.echo_reason = RejectReason::none;
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::bad_stance);
  v = stance();
  v.echo_answer = EchoAnswer::consent;  // a consent with a reason
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::bad_stance);
  v = stance();
  v.negotiates = false;  // a stance from a vehicle that says it does not negotiate
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::bad_stance);
  v = good();
  v.echo_request = 4;  // a request id without a requester
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::bad_stance);
}

TEST(Validate, LanesMustBeKnown) {
  auto v = good();
  v.lane = kLimits.lane_count;
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::unknown_lane);
  v.lane = -1;
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::unknown_lane);
  v.lane = kLimits.lane_count - 1;
  EXPECT_FALSE(validate(v, kNow, kLimits));
}

TEST(Validate, StampsAtTheirBoundaries) {
  auto v = good();
  v.stamp = kNow + kLimits.max_future;
  EXPECT_FALSE(validate(v, kNow, kLimits));
  v.stamp += std::chrono::nanoseconds{1};
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::stamp_in_future);
  v.stamp = kNow - kLimits.max_age;
  EXPECT_FALSE(validate(v, kNow, kLimits));
  v.stamp -= std::chrono::nanoseconds{1};
  EXPECT_EQ(validate(v, kNow, kLimits), Refusal::stamp_too_old);
}

// A request from a to b and its response, both valid at kNow.
MergeRequest request_a_to_b() {
  MergeRequest r;
  r.from = "a";
  r.to = "b";
  r.request_id = 1;
  r.sent_at = kNow;
  return r;
}

MergeResponse response_b_to_a() {
  MergeResponse s;
  s.from = "b";
  s.to = "a";
  s.request_id = 1;
  s.sent_at = kNow;
  return s;
}

MergeStatus status_of_a() {
  MergeStatus st;
  st.vehicle = "a";  // a status's request_id may be 0: it did not follow a negotiation
  st.stamp = kNow;
  return st;
}

TEST(Validate, NegotiationMessages) {
  MergeRequest r = request_a_to_b();
  EXPECT_FALSE(validate(r, kNow, kLimits));
  r.version = 1;  // version 1's negotiation messages are refused by name
  EXPECT_EQ(validate(r, kNow, kLimits), Refusal::bad_version);
  r.version = 3;
  EXPECT_EQ(validate(r, kNow, kLimits), Refusal::bad_version);
  r.version = protocol_version;
  r.to = "a";
  EXPECT_EQ(validate(r, kNow, kLimits), Refusal::self_addressed);

  MergeResponse s = response_b_to_a();
  EXPECT_FALSE(validate(s, kNow, kLimits));
  s.reason = static_cast<RejectReason>(200);
  EXPECT_EQ(validate(s, kNow, kLimits), Refusal::unknown_enum);

  MergeStatus st = status_of_a();
  EXPECT_FALSE(validate(st, kNow, kLimits));
  st.phase = last_merge_phase;
  st.reason = last_status_reason;
  EXPECT_FALSE(validate(st, kNow, kLimits));
  st.phase = static_cast<MergePhase>(static_cast<int>(last_merge_phase) + 1);
  EXPECT_EQ(validate(st, kNow, kLimits), Refusal::unknown_enum);
  st.phase = MergePhase::declined;
  st.reason = static_cast<StatusReason>(static_cast<int>(last_status_reason) + 1);
  EXPECT_EQ(validate(st, kNow, kLimits), Refusal::unknown_enum);
}

// 0 means "no request" in statuses and stances: a request or a response carrying it is refused, so no responder can
// be led to grant with grant_request 0 (a stance its own outgoing validation refuses, which silenced its states).
TEST(Validate, RequestIdZeroIsRefusedInRequestsAndResponses) {
  MergeRequest r = request_a_to_b();
  r.request_id = 0;
  EXPECT_EQ(validate(r, kNow, kLimits), Refusal::out_of_range);
  r.request_id = 1;
  EXPECT_FALSE(validate(r, kNow, kLimits));
  r.request_id = std::numeric_limits<RequestId>::max();
  EXPECT_FALSE(validate(r, kNow, kLimits));
  r.request_id = 0;
  r.to = "a";  // self-addressing is reported before the id
  EXPECT_EQ(validate(r, kNow, kLimits), Refusal::self_addressed);

  MergeResponse s = response_b_to_a();
  s.request_id = 0;
  EXPECT_EQ(validate(s, kNow, kLimits), Refusal::out_of_range);
  s.request_id = 1;
  EXPECT_FALSE(validate(s, kNow, kLimits));
  s.request_id = 0;
  s.version = 1;  // the version is reported first
  EXPECT_EQ(validate(s, kNow, kLimits), Refusal::bad_version);

  MergeStatus st = status_of_a();
  st.request_id = 0;
  EXPECT_FALSE(validate(st, kNow, kLimits));
}

TEST(Validate, AnIntentMayBeOldButNotFromTheFuture) {
  MergeIntent i;
  i.vehicle = "a";
  i.since = Time{0};
  EXPECT_FALSE(validate(i, seconds{10000}, kLimits));
  i.since = seconds{10000} + kLimits.max_future + std::chrono::nanoseconds{1};
  EXPECT_EQ(validate(i, seconds{10000}, kLimits), Refusal::stamp_in_future);
}

TEST(Validate, EveryRefusalHasAName) {
  for (std::size_t i = 0; i < refusal_count; ++i) EXPECT_STRNE(to_string(static_cast<Refusal>(i)), "unknown");
}

}  // namespace
}  // namespace row::transport
