#include "row/sim/world.hpp"

#include <algorithm>

#include "row/protocol/message_text.hpp"

namespace row::sim {

/// One vehicle's own view when channel faults are set: what its channel let through.
struct World::Receiver {
  transport::FaultyChannel channel;
  Perception perceived;
};

World::World(const Params& params, Duration step) : params_(params), step_(step) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

Vehicle& World::add(const VehicleSetup& setup, Rng rng, std::uint64_t channel_seed) {
  vehicles_.push_back(std::make_unique<Vehicle>(setup, params_, rng));
  Vehicle& v = *vehicles_.back();
  perception_[setup.id] = Perceived{v.state(), false};
  if (faults_.any()) {
    receivers_.push_back(Receiver{transport::FaultyChannel(faults_, channel_seed, step_), {}});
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
  out.reserve(vehicles_.size());
  for (const auto& v : vehicles_) {
    if (v->liveness() == Liveness::alive) out.push_back(v->state());
  }
  return out;
}

void World::deliver(std::size_t index, const std::vector<Message>& arrived, std::vector<Message>& inbox) {
  const VehicleId& self = vehicles_[index]->setup().id;
  const bool faulty = !receivers_.empty();
  std::vector<Message> heard;
  for (const auto& m : arrived) {
    if (sender_of(m) == self) continue;
    if (faulty) {
      receivers_[index].channel.push(m, now_);
    } else {
      heard.push_back(m);
    }
  }
  if (faulty) receivers_[index].channel.pop_due(now_, heard);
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
  std::vector<Message> arrived;
  for (const auto& m : in_flight_) {
    if (const auto refusal = transport::validate(m, now_, transport::ValidationLimits{})) {
      ++refused_[static_cast<std::size_t>(*refusal)];
    } else {
      arrived.push_back(m);
    }
  }
  std::sort(arrived.begin(), arrived.end(), canonical_less);  // the order a lockstep fleet delivers them in

  std::vector<Message> sent;
  std::vector<Message> raw;  // malformed on purpose: they meet the seam's validation, observers never see them
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    Vehicle& v = *vehicles_[i];
    if (v.liveness() != Liveness::alive) continue;
    std::vector<Message> inbox;
    deliver(i, arrived, inbox);
    v.step(now_, step_, receivers_.empty() ? perception_ : receivers_[i].perceived, inbox, sent);
    if (v.liveness() != Liveness::alive) continue;  // died in this step: it wrote nothing
    for (const auto& m : v.raw_extras()) raw.push_back(m);
  }
  for (const auto& m : sent) {
    if (on_message) on_message(m, now_);
  }
  now_ += step_;
  std::vector<Message> next = std::move(sent);
  next.insert(next.end(), raw.begin(), raw.end());
  for (const auto& v : vehicles_) {
    if (v->liveness() != Liveness::alive) continue;
    perception_[v->setup().id].state = v->state();
    if (!receivers_.empty()) {
      next.emplace_back(v->state());
    }
    if (on_message) on_message(v->state(), now_);
  }
  in_flight_ = std::move(next);
}

}  // namespace row::sim
