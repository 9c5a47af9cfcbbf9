#include "row/sim/world.hpp"

#include <algorithm>

#include "row/protocol/message_text.hpp"

namespace row::sim {

World::World(const Params& params, Duration step) : params_(params), step_(step) {}

Vehicle& World::add(const VehicleSetup& setup, Rng rng) {
  vehicles_.push_back(std::make_unique<Vehicle>(setup, params_, rng));
  Vehicle& v = *vehicles_.back();
  perception_[setup.id] = Perceived{v.state(), false};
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
  for (const auto& v : vehicles_) out.push_back(v->state());
  return out;
}

void World::step() {
  std::vector<Message> sent;
  for (auto& v : vehicles_) {
    // Each vehicle hears every message of the previous step but its own.
    std::vector<Message> inbox;
    for (const auto& m : in_flight_) {
      if (sender_of(m) != v->setup().id) inbox.push_back(m);
    }
    std::sort(inbox.begin(), inbox.end(), canonical_less);  // the order a lockstep fleet delivers them in
    v->step(now_, step_, perception_, inbox, sent);
  }
  for (const auto& m : sent) {
    if (on_message) on_message(m, now_);
  }
  now_ += step_;
  for (const auto& v : vehicles_) {
    perception_[v->setup().id].state = v->state();
    if (on_message) on_message(v->state(), now_);
  }
  in_flight_ = std::move(sent);
}

}  // namespace row::sim
