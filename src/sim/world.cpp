#include "row/sim/world.hpp"

#include <algorithm>
#include <cmath>

#include "row/core/perception.hpp"

namespace row::sim {

std::vector<Collision> find_collisions(const std::vector<VehicleState>& states, Time now, const Params& p) {
  std::vector<Collision> out;
  for (std::size_t i = 0; i < states.size(); ++i) {
    for (std::size_t j = i + 1; j < states.size(); ++j) {
      const VehicleState& a = states[i];
      const VehicleState& b = states[j];
      if (std::abs(a.position_m - b.position_m) >= p.vehicle_length_m) continue;
      const bool share_lane = occupies_lane(a, b.lane) || occupies_lane(a, b.target_lane) || occupies_lane(b, a.lane);
      if (!share_lane) continue;
      const bool a_behind = a.position_m < b.position_m || (a.position_m == b.position_m && a.id < b.id);
      out.push_back(a_behind ? Collision{a.id, b.id, now} : Collision{b.id, a.id, now});
    }
  }
  return out;
}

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
