// The faults that bend a vehicle's motion: f2 accelerating after consent (6.2.1), f1 closing in early (Fig 14),
// V_b merging without negotiation (6.2.2), a merging vehicle that moves before the answer.
#include <algorithm>

#include "agents.hpp"

namespace row::faults {
namespace {

bool moving_into(const VehicleState& v, LaneIndex lane) noexcept { return v.lane != lane && v.target_lane == lane; }

/// @return true when `x` is the nearest vehicle ahead of `self` among those occupying `lane` (nobody between).
bool nearest_ahead(const VehicleState& self, const VehicleState& x, LaneIndex lane, const Perception& perceived) {
  if (x.position_m <= self.position_m) return false;
  for (const auto& [id, o] : perceived) {
    if (id == self.id || id == x.id || !occupies_lane(o.state, lane)) continue;
    if (o.state.position_m > self.position_m && o.state.position_m < x.position_m) return false;
  }
  return true;
}

}  // namespace

void MotionFault::track(Time now, bool on) {
  if (on && !triggered_at_) triggered_at_ = now;
  if (!on) triggered_at_.reset();
}

double MotionFault::acceleration(Time now, const VehicleState& self, double chosen) {
  if (!triggered_at_ || now < *triggered_at_ + setup_.start_after) return chosen;
  if (self.speed_mps >= setup_.up_to_speed_mps) return std::min(chosen, 0.0);
  return setup_.accel_mps2;
}

void AccelerateAfterConsent::hear(Time now, const VehicleState& self, const Perception& perceived,
                                  const std::vector<Message>&) {
  bool on = false;
  for (const auto& [id, o] : perceived) {
    if (moving_into(o.state, self.lane) && nearest_ahead(self, o.state, self.lane, perceived)) on = true;
  }
  track(now, on);
}

void CloseInEarly::hear(Time now, const VehicleState& self, const Perception& perceived, const std::vector<Message>&) {
  bool on = false;
  for (const auto& [id, o] : perceived) {
    const bool leaving = o.state.lane == self.lane && o.state.target_lane != self.lane;
    if (leaving && nearest_ahead(self, o.state, self.lane, perceived)) on = true;
  }
  track(now, on);
}

void MergeWithoutNegotiation::hear(Time now, const VehicleState& self, const Perception& perceived,
                                   const std::vector<Message>&) {
  if (triggered_at_ || done_) return;
  for (const auto& [id, o] : perceived) {
    if (id != self.id && moving_into(o.state, setup_.target_lane)) triggered_at_ = now;
  }
}

std::optional<LaneIndex> MergeWithoutNegotiation::lane_change(Time now, const VehicleState& self) {
  if (done_ || !triggered_at_ || now < *triggered_at_ + setup_.start_after || self.lane == setup_.target_lane) {
    return std::nullopt;
  }
  done_ = true;
  return setup_.target_lane;
}

void MergeBeforeAnswer::filter(Time now, const VehicleState&, std::vector<Message>& outbox) {
  for (const auto& m : outbox) {
    if (const auto* r = std::get_if<MergeRequest>(&m); r && !asked_) asked_ = std::make_pair(now, r->target_lane);
  }
}

std::optional<LaneIndex> MergeBeforeAnswer::lane_change(Time now, const VehicleState& self) {
  if (done_ || !asked_ || now < asked_->first + setup_.start_after || self.lane == asked_->second) return std::nullopt;
  done_ = true;
  return asked_->second;
}

}  // namespace row::faults
