#include "row/host/vehicle_host.hpp"

#include <algorithm>

#include "row/faults/fault_agents.hpp"
#include "row/protocol/message_text.hpp"

namespace row {

VehicleHost::VehicleHost(const VehicleSetup& setup, const Params& params, Rng rng, const ChannelFaults& faults,
                         std::uint64_t channel_seed, Duration step)
    : fault_(make_fault_agent(setup.fault, setup.id, params)),
      vehicle_(std::make_unique<Vehicle>(setup, params, rng, fault_.get())) {
  if (faults.any()) channel_.emplace(faults, channel_seed, step);
}

VehicleHost::~VehicleHost() = default;
VehicleHost::VehicleHost(VehicleHost&&) noexcept = default;
VehicleHost& VehicleHost::operator=(VehicleHost&&) noexcept = default;

void VehicleHost::know(const VehicleState& s) { perceived_[s.id] = Perceived{s, false}; }

void VehicleHost::lose(const VehicleId& peer) {
  if (auto it = perceived_.find(peer); it != perceived_.end()) it->second.lost = true;
}

void VehicleHost::hear(Time now, const std::vector<Message>& arrived, bool through_channel) {
  const std::vector<Message>* in = &arrived;
  if (!std::is_sorted(arrived.begin(), arrived.end(), canonical_less)) {  // the in-process world sorts once for all
    sorted_.assign(arrived.begin(), arrived.end());
    std::sort(sorted_.begin(), sorted_.end(), canonical_less);
    in = &sorted_;
  }
  if (!channel_ || !through_channel) {
    for (const auto& m : *in) {
      if (sender_of(m) != id()) file(m);
    }
    return;
  }
  for (const auto& m : *in) {
    if (sender_of(m) != id()) channel_->push(m, now);
  }
  heard_.clear();
  channel_->pop_due(now, heard_);
  for (const auto& m : heard_) file(m);
}

void VehicleHost::file(const Message& m) {
  if (const auto* s = std::get_if<VehicleState>(&m)) {
    know(*s);
  } else {
    inbox_.push_back(m);
  }
}

// A step's messages are a set on the receiving side (docs/protocol.md 1.6): a second identical message of one step
// would be written, counted by the lockstep clock, and then filed as one. Only the first of identical ones is sent.
void VehicleHost::drop_repeats(std::vector<Message>& sent) {
  std::vector<Message> kept;
  kept.reserve(sent.size());
  for (auto& m : sent) {
    if (std::find(kept.begin(), kept.end(), m) == kept.end()) kept.push_back(std::move(m));
  }
  sent.swap(kept);
}

const HostStep& VehicleHost::step(Time now, Duration dt, const Perception& shared) {
  out_.sent.clear();
  out_.raw.clear();
  vehicle_->step(now, dt, shared, inbox_, out_.sent);
  drop_repeats(out_.sent);
  inbox_.clear();
  out_.alive = vehicle_->liveness() == Liveness::alive;
  if (out_.alive) {
    out_.raw = vehicle_->raw_extras();
  } else {
    out_.sent.clear();
  }
  next_ = now + dt;
  return out_;
}

}  // namespace row
