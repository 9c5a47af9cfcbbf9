#include "row/sim/world.hpp"

#include <algorithm>

#include "row/protocol/message_text.hpp"

namespace row::sim {

World::World(const Params& params, Duration step) : params_(params), step_(step) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

Vehicle& World::add(const VehicleSetup& setup, Rng rng, std::uint64_t channel_seed) {
  hosts_.emplace_back(setup, params_, rng, faults_, channel_seed, step_);
  perception_[setup.id] = Perceived{hosts_.back().vehicle().state(), false};
  slots_.clear();  // an id inserted in order moves the later entries
  for (const auto& other : hosts_) {
    slots_.push_back(static_cast<std::size_t>(perception_.find(other.id()) - perception_.begin()));
  }
  if (faulty()) {  // each perceives through its own channel, from the initial states on
    for (auto& h : hosts_) {
      for (const auto& other : hosts_) h.know(other.vehicle().state());
    }
  }
  return hosts_.back().vehicle();
}

Vehicle* World::find(const VehicleId& id) noexcept {
  for (auto& h : hosts_) {
    if (h.id() == id) return &h.vehicle();
  }
  return nullptr;
}

std::vector<VehicleState> World::states() const {
  std::vector<VehicleState> out;
  states(out);
  return out;
}

void World::states(std::vector<VehicleState>& out) const {
  std::size_t n = 0;
  for (const auto& h : hosts_) {
    if (h.liveness() != Liveness::alive) continue;
    if (n < out.size()) {
      out[n] = h.vehicle().state();
    } else {
      out.push_back(h.vehicle().state());
    }
    ++n;
  }
  out.resize(n);
}

void World::step() {
  // What arrives this step: the previous step's messages and states, each checked as the seam checks it.
  std::vector<Message>& arrived = arrived_;
  arrived.clear();
  for (auto& m : in_flight_) {
    if (const auto refusal = validate(m, now_, ValidationLimits{})) {
      ++refused_[static_cast<std::size_t>(*refusal)];
    } else {
      arrived.push_back(std::move(m));
    }
  }
  std::sort(arrived.begin(), arrived.end(), canonical_less);  // the order a lockstep fleet delivers them in

  std::vector<Message>& sent = sent_;
  std::vector<Message>& raw = raw_;  // malformed on purpose: they meet the seam's validation, observers never see them
  sent.clear();
  raw.clear();
  for (auto& h : hosts_) {
    if (h.liveness() != Liveness::alive) continue;
    h.hear(now_, arrived);  // clean channels carry no states: every vehicle perceives perception_
    const HostStep& out = faulty() ? h.step(now_, step_) : h.step(now_, step_, perception_);
    sent.insert(sent.end(), out.sent.begin(), out.sent.end());
    raw.insert(raw.end(), out.raw.begin(), out.raw.end());  // died in this step: it wrote nothing
  }
  for (const auto& m : sent) {
    if (on_message) on_message(m, now_);
    if (on_sent) on_sent(m, now_);
  }
  now_ += step_;
  in_flight_.clear();
  in_flight_.swap(sent);  // in_flight_ was emptied above; sent_ keeps its old memory for the next step
  std::vector<Message>& next = in_flight_;
  next.insert(next.end(), raw.begin(), raw.end());
  const auto entries = perception_.begin();
  for (std::size_t i = 0; i < hosts_.size(); ++i) {
    const VehicleHost& h = hosts_[i];
    if (h.liveness() != Liveness::alive) continue;
    const VehicleState& state = h.vehicle().state();
    entries[static_cast<std::ptrdiff_t>(slots_[i])].second.state = state;
    if (faulty()) next.emplace_back(state);
    if (on_message) on_message(state, now_);
  }
}

}  // namespace row::sim
