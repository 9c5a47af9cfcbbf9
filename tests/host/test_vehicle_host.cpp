// The sans-I/O vehicle host: what it hears (its own samples dropped, states into the perception, the rest into the
// inbox, canonical order, the channel), the step's output and its deadline, lost peers, a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>

#include "row/host/vehicle_host.hpp"
#include "row/protocol/message_text.hpp"

namespace row {
namespace {

using std::chrono::milliseconds;

constexpr Duration step = milliseconds{100};

VehicleSetup driving(const char* id, LaneIndex lane, double x) {
  VehicleSetup s;
  s.id = id;
  s.lane = lane;
  s.target_lane = lane;
  s.position_m = x;
  return s;
}

VehicleState state_of(const char* id, LaneIndex lane, double x, Time stamp) {
  VehicleState s;
  s.id = id;
  s.lane = lane;
  s.target_lane = lane;
  s.position_m = x;
  s.speed_mps = 20.0;
  s.stamp = stamp;
  return s;
}

MergeRequest request_to(const char* to, Time at) {
  MergeRequest r;
  r.request_id = 7;
  r.from = "ego";
  r.to = to;
  r.target_lane = 2;
  r.sent_at = at;
  r.gap_m = 40.0;
  return r;
}

ChannelFaults dropping_states(double p) {
  ChannelFaults f;
  f.of(Topic::vehicle_state).drop = p;
  return f;
}

TEST(VehicleHost, ItsOwnSamplesAreNotHeardAStateGoesToThePerception) {
  VehicleHost host(driving("f2", 2, 0.0), Params{}, Rng(1));
  host.hear(Time{0}, {Message{state_of("f2", 2, 99.0, Time{0})}, Message{state_of("ego", 1, 30.0, Time{0})}});
  ASSERT_EQ(host.perceived().size(), 1u);
  EXPECT_EQ(host.perceived().begin()->first, "ego");
  EXPECT_DOUBLE_EQ(host.perceived().begin()->second.state.position_m, 30.0);
}

TEST(VehicleHost, NextDeadlineIsTheEndOfTheLastStep) {
  VehicleHost host(driving("f2", 2, 0.0), Params{}, Rng(1));
  EXPECT_EQ(host.next_deadline(), Time{0});
  host.step(Time{0}, step);
  EXPECT_EQ(host.next_deadline(), step);
  host.step(step, step);
  EXPECT_EQ(host.next_deadline(), 2 * step);
}

TEST(VehicleHost, ARequestIsAnsweredInTheStepAfterItWasHeardAndTheInboxEmpties) {
  // f2 far behind the ego: a rational responder consents (the answer is stamped with the step that heard it).
  VehicleHost host(driving("f2", 2, 0.0), Params{}, Rng(1));
  host.hear(Time{0}, {Message{state_of("ego", 1, 60.0, Time{0})}});
  host.step(Time{0}, step);
  host.hear(step, {Message{request_to("f2", Time{0})}, Message{state_of("ego", 1, 62.0, step)}});
  const HostStep& answered = host.step(step, step);
  ASSERT_TRUE(answered.alive);
  const auto it = std::find_if(answered.sent.begin(), answered.sent.end(),
                               [](const Message& m) { return std::holds_alternative<MergeResponse>(m); });
  ASSERT_NE(it, answered.sent.end());
  EXPECT_EQ(std::get<MergeResponse>(*it).to, "ego");
  EXPECT_EQ(std::get<MergeResponse>(*it).sent_at, step);
  const HostStep& next = host.step(2 * step, step);  // nothing heard since: no second answer
  EXPECT_TRUE(std::none_of(next.sent.begin(), next.sent.end(),
                           [](const Message& m) { return std::holds_alternative<MergeResponse>(m); }));
}

// A requester that did not see the answer sends the request again; the repeat is the stored answer, stamped with
// the step it is written in, so a lockstep receiver files it under the step its sender counts it in (a repeat that
// kept the first answer's stamp was filed under an old step and stalled the fleet).
TEST(VehicleHost, ARepeatedRequestIsAnsweredAgainStampedWithTheStepItIsWrittenIn) {
  VehicleHost host(driving("f2", 2, 0.0), Params{}, Rng(1));
  host.hear(Time{0}, {Message{state_of("ego", 1, 60.0, Time{0})}});
  host.step(Time{0}, step);
  host.hear(step, {Message{request_to("f2", Time{0})}, Message{state_of("ego", 1, 62.0, step)}});
  const auto response_of = [](const HostStep& s) {
    const auto it = std::find_if(s.sent.begin(), s.sent.end(),
                                 [](const Message& m) { return std::holds_alternative<MergeResponse>(m); });
    return it == s.sent.end() ? std::optional<MergeResponse>{} : std::get<MergeResponse>(*it);
  };
  const auto first = response_of(host.step(step, step));
  ASSERT_TRUE(first);
  for (int k = 2; k < 5; ++k) host.step(k * step, step);
  host.hear(5 * step, {Message{request_to("f2", 5 * step)}, Message{state_of("ego", 1, 70.0, 5 * step)}});
  const auto again = response_of(host.step(5 * step, step));
  ASSERT_TRUE(again);
  EXPECT_EQ(again->decision, first->decision);
  EXPECT_EQ(again->reason, first->reason);
  EXPECT_EQ(again->request_id, first->request_id);
  EXPECT_EQ(again->sent_at, 5 * step);
}

TEST(VehicleHost, ALostPeerStaysInThePerceptionMarkedLostUntilItsNextState) {
  VehicleHost host(driving("f2", 2, 0.0), Params{}, Rng(1));
  host.hear(Time{0}, {Message{state_of("ego", 1, 30.0, Time{0})}});
  host.lose("ego");
  host.lose("nobody");  // unknown: nothing to mark, nothing added
  ASSERT_EQ(host.perceived().size(), 1u);
  EXPECT_TRUE(host.perceived().begin()->second.lost);
  host.hear(step, {Message{state_of("ego", 1, 32.0, step)}});
  EXPECT_FALSE(host.perceived().begin()->second.lost);
}

TEST(VehicleHost, TheChannelIsPassedOnlyWhenAsked) {
  // A channel that drops every state: the initial states (through_channel = false) are heard, later ones are not.
  VehicleHost host(driving("f2", 2, 0.0), Params{}, Rng(1), dropping_states(1.0), 5, step);
  host.hear(Time{0}, {Message{state_of("ego", 1, 30.0, Time{0})}}, false);
  host.hear(step, {Message{state_of("ego", 1, 32.0, step)}});
  ASSERT_EQ(host.perceived().size(), 1u);
  EXPECT_DOUBLE_EQ(host.perceived().begin()->second.state.position_m, 30.0);
  ASSERT_NE(host.channel_stats(), nullptr);
  EXPECT_EQ(host.channel_stats()->dropped, 1u);
  EXPECT_EQ(VehicleHost(driving("x", 1, 0.0), Params{}, Rng(1)).channel_stats(), nullptr);  // clean: no channel
}

TEST(VehicleHost, ArrivalsAreHeardInCanonicalOrderWhateverOrderTheyCameIn) {
  // Two hosts with the same channel seed: the channel draws per sample in the order it is handed the samples, so
  // only a host that sorts hears the same from a shuffled arrival as from a sorted one.
  std::vector<Message> sorted;
  for (int i = 0; i < 20; ++i) {
    const std::string id = "v" + std::to_string(10 + i);
    sorted.emplace_back(state_of(id.c_str(), 1, 10.0 * i, step));
  }
  std::sort(sorted.begin(), sorted.end(), canonical_less);
  std::vector<Message> shuffled(sorted.rbegin(), sorted.rend());
  VehicleHost a(driving("f2", 2, 0.0), Params{}, Rng(1), dropping_states(0.5), 9, step);
  VehicleHost b(driving("f2", 2, 0.0), Params{}, Rng(1), dropping_states(0.5), 9, step);
  a.hear(step, sorted);
  b.hear(step, shuffled);
  ASSERT_EQ(a.perceived().size(), b.perceived().size());
  EXPECT_GT(a.perceived().size(), 0u);
  EXPECT_LT(a.perceived().size(), sorted.size());
  auto ib = b.perceived().begin();
  for (const auto& [id, p] : a.perceived()) EXPECT_EQ(id, (ib++)->first);
}

TEST(VehicleHost, ASharedPerceptionIsWhatTheStepSeesNotItsOwn) {
  // Its own perception holds nothing; the shared one holds a vehicle right ahead in its lane: it brakes.
  VehicleHost host(driving("f2", 2, 0.0), Params{}, Rng(1));
  Perception shared;
  shared["l"] = Perceived{state_of("l", 2, 6.0, Time{0}), false};
  shared["l"].state.speed_mps = 0.0;
  host.step(Time{0}, step, shared);
  EXPECT_LT(host.vehicle().state().accel_mps2, 0.0);
  VehicleHost alone(driving("f2", 2, 0.0), Params{}, Rng(1));
  alone.step(Time{0}, step);
  EXPECT_GE(alone.vehicle().state().accel_mps2, 0.0);
}

TEST(VehicleHost, ACrashedVehicleSendsNothingAndSaysSo) {
  VehicleSetup f2 = driving("f2", 2, 0.0);
  f2.fault.kind = FaultKind::crash;  // start_after 0: at the first request addressed to it
  VehicleHost host(f2, Params{}, Rng(1));
  host.hear(Time{0}, {Message{state_of("ego", 1, 60.0, Time{0})}});
  EXPECT_TRUE(host.step(Time{0}, step).alive);
  host.hear(step, {Message{request_to("f2", Time{0})}});
  const HostStep& out = host.step(step, step);
  EXPECT_FALSE(out.alive);
  EXPECT_TRUE(out.sent.empty());
  EXPECT_TRUE(out.raw.empty());
  EXPECT_EQ(host.liveness(), Liveness::crashed);
}

}  // namespace
}  // namespace row
