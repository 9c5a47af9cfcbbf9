#pragma once
/// @file
/// @brief The in-process world: vehicles driven through the same VehicleHost as a `row vehicle` process, stepped in
/// lockstep under a manual clock, with every message delivered to every other vehicle at the next step (as DDS
/// lockstep does).
///
/// What a `row vehicle` process does at its seam, the world does too: every sample is validated
/// (transport/validation.hpp) before a vehicle hears it, and with channel faults set, each receiver's samples go
/// through its own seeded FaultyChannel. A vehicle its fault agent crashed or froze stops stepping and publishing;
/// the others keep its last state, which goes stale.

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "row/host/vehicle_host.hpp"
#include "row/protocol/channel_faults.hpp"
#include "row/protocol/validation.hpp"
#include "row/vehicle/referee.hpp"
#include "row/vehicle/vehicle.hpp"

namespace row::sim {

using row::Collision;
using row::find_collisions;

class World {
 public:
  World(const Params& params, Duration step);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Channel faults for every receiver; set before add().
  void set_channel_faults(const ChannelFaults& faults) { faults_ = faults; }

  /// Adds a vehicle; its responder draws come from `rng`, its channel's from `channel_seed`. Ids must be unique.
  /// @return the vehicle.
  Vehicle& add(const VehicleSetup& setup, Rng rng, std::uint64_t channel_seed = 0);

  /// @brief One lockstep step: every vehicle sees the states and messages of the previous step, decides and moves;
  /// then the new states and messages are published. Observers see every message and every state.
  void step();

  Time now() const noexcept { return now_; }
  Duration step_length() const noexcept { return step_; }
  /// The vehicles' hosts, in the order they were added.
  const std::vector<VehicleHost>& hosts() const noexcept { return hosts_; }
  Vehicle* find(const VehicleId& id) noexcept;
  /// The states of the vehicles still running (crashed and frozen ones are not on the road's record any more).
  std::vector<VehicleState> states() const;
  /// states() into `out` (cleared first), reusing its memory: what a trial's loop calls every step.
  void states(std::vector<VehicleState>& out) const;
  /// Samples refused by validation, by reason, over all receivers.
  const std::array<std::uint64_t, refusal_count>& refused() const noexcept { return refused_; }

  /// Called for every message sent, with the time it was sent.
  std::function<void(const Message&, Time)> on_message;
  /// Called for every message a vehicle sent, but not for the states (which on_message sees too): what a referee
  /// observes, without a copy of every state each step.
  std::function<void(const Message&, Time)> on_sent;

 private:
  bool faulty() const noexcept { return faults_.any(); }

  Params params_;
  Duration step_;
  Time now_{};
  ChannelFaults faults_;
  std::vector<VehicleHost> hosts_;  // one per vehicle; with channel faults each perceives through its own channel
  Perception perception_;           // every vehicle's state at now_: what each perceives on clean channels
  std::vector<Message> in_flight_;  // sent during the previous step
  std::vector<std::size_t> slots_;  // per vehicle, the rank of its id in perception_ (its entry never moves after add)
  // Scratch of step(), kept to reuse their memory.
  std::vector<Message> arrived_;
  std::vector<Message> sent_;
  std::vector<Message> raw_;
  std::array<std::uint64_t, refusal_count> refused_{};
};

}  // namespace row::sim
