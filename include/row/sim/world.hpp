#pragma once
/// @file
/// @brief The in-process world: vehicles driven by the same Vehicle objects as the fleet, stepped in lockstep under
/// a manual clock, with every message delivered to every other vehicle at the next step (as DDS lockstep does).

#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "row/core/referee.hpp"
#include "row/core/vehicle.hpp"

namespace row::sim {

using row::Collision;
using row::find_collisions;

class World {
 public:
  World(const Params& params, Duration step);

  /// Adds a vehicle; its responder draws come from `rng`. Ids must be unique. @return the vehicle.
  Vehicle& add(const VehicleSetup& setup, Rng rng);

  /// @brief One lockstep step: every vehicle sees the states and messages of the previous step, decides and moves;
  /// then the new states and messages are published. Observers see every message and every state.
  void step();

  Time now() const noexcept { return now_; }
  Duration step_length() const noexcept { return step_; }
  const std::vector<std::unique_ptr<Vehicle>>& vehicles() const noexcept { return vehicles_; }
  Vehicle* find(const VehicleId& id) noexcept;
  std::vector<VehicleState> states() const;

  /// Called for every message sent, with the time it was sent.
  std::function<void(const Message&, Time)> on_message;

 private:
  Params params_;
  Duration step_;
  Time now_{};
  std::vector<std::unique_ptr<Vehicle>> vehicles_;
  Perception perception_;             // every vehicle's state at now_
  std::vector<Message> in_flight_;    // sent during the previous step
};

}  // namespace row::sim
