#include "row/sim/world.hpp"

#include <algorithm>

#include "row/faults/fault_agents.hpp"
#include "row/protocol/message_text.hpp"

namespace row::sim {

/// One vehicle's own view when channel faults are set: what its channel let through.
struct World::Receiver {
  FaultyChannel channel;
  Perception perceived;
};

World::World(const Params& params, Duration step) : params_(params), step_(step) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

Vehicle& World::add(const VehicleSetup& setup, Rng rng, std::uint64_t channel_seed) {
  fault_agents_.push_back(make_fault_agent(setup.fault, setup.id, params_));
  vehicles_.push_back(std::make_unique<Vehicle>(setup, params_, rng, fault_agents_.back().get()));
  Vehicle& v = *vehicles_.back();
  perception_[setup.id] = Perceived{v.state(), false};
  slots_.clear();  // an id inserted in order moves the later entries
  for (const auto& other : vehicles_) {
    slots_.push_back(static_cast<std::size_t>(perception_.find(other->setup().id) - perception_.begin()));
  }
  if (faults_.any()) {
    receivers_.push_back(Receiver{FaultyChannel(faults_, channel_seed, step_), {}});
    for (auto& r : receivers_) {
      for (const auto& other : vehicles_) r.perceived[other->setup().id] = Perceived{other->state(), false};
    }
  }
  return v;
}

Vehicle* World::find(const VehicleId& id) noexcept {
  for (auto& v : vehicles_) {
    if (v->setup().id == id) return v.get();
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
  for (const auto& v : vehicles_) {
    if (v->liveness() != Liveness::alive) continue;
    if (n < out.size()) {
      out[n] = v->state();
    } else {
      out.push_back(v->state());
    }
    ++n;
  }
  out.resize(n);
}

void World::deliver(std::size_t index, const std::vector<Message>& arrived, std::vector<Message>& inbox) {
  const VehicleId& self = vehicles_[index]->setup().id;
  const bool faulty = !receivers_.empty();
  if (!faulty) {  // what a clean channel delivers: every other vehicle's message as sent (states go by perception_)
    for (const auto& m : arrived) {
      if (!std::holds_alternative<VehicleState>(m) && sender_of(m) != self) inbox.push_back(m);
    }
    return;
  }
  std::vector<Message>& heard = heard_;
  heard.clear();
  for (const auto& m : arrived) {
    if (sender_of(m) == self) continue;
    receivers_[index].channel.push(m, now_);
  }
  receivers_[index].channel.pop_due(now_, heard);
  for (auto& m : heard) {
    if (const auto* s = std::get_if<VehicleState>(&m)) {
      if (faulty) receivers_[index].perceived[s->id] = Perceived{*s, false};
    } else {
      inbox.push_back(std::move(m));
    }
  }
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
  const Perception& shared = perception_;
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    Vehicle& v = *vehicles_[i];
    if (v.liveness() != Liveness::alive) continue;
    std::vector<Message>& inbox = inbox_;
    inbox.clear();
    deliver(i, arrived, inbox);
    v.step(now_, step_, receivers_.empty() ? shared : receivers_[i].perceived, inbox, sent);
    if (v.liveness() != Liveness::alive) continue;  // died in this step: it wrote nothing
    for (const auto& m : v.raw_extras()) raw.push_back(m);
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
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    const Vehicle& v = *vehicles_[i];
    if (v.liveness() != Liveness::alive) continue;
    entries[static_cast<std::ptrdiff_t>(slots_[i])].second.state = v.state();
    if (!receivers_.empty()) {
      next.emplace_back(v.state());
    }
    if (on_message) on_message(v.state(), now_);
  }
}

}  // namespace row::sim
