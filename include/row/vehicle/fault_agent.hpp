#pragma once
/// @file
/// @brief The interface through which a fault-injection agent bends a Vehicle's behaviour in one named way
/// (FaultSetup). The agents themselves are in row::faults (row/faults/fault_agents.hpp); whoever runs a vehicle
/// builds its agent there and hands it to the Vehicle, which does not own it. No I/O: an agent only changes what
/// the vehicle decides and sends; whoever runs the vehicle (the in-process world, a `row vehicle` process)
/// carries out a crash or a freeze by what liveness() says.

#include <optional>
#include <vector>

#include "row/vehicle/fault_setup.hpp"
#include "row/vehicle/perception.hpp"

namespace row {

enum class Liveness : std::uint8_t {
  alive = 0,
  crashed,  ///< gone: the process dies without a word
  frozen,   ///< alive but silent: publishes nothing more
};

class FaultAgent {
 public:
  virtual ~FaultAgent() = default;
  /// At the start of a step: what the vehicle perceives and heard.
  virtual void hear(Time now, const VehicleState& self, const Perception& perceived, const std::vector<Message>& inbox);
  /// @return the acceleration to apply instead of `chosen`.
  virtual double acceleration(Time now, const VehicleState& self, double chosen);
  /// @return a lane to start moving into now, against the vehicle's own logic.
  virtual std::optional<LaneIndex> lane_change(Time now, const VehicleState& self);
  /// @return whether the vehicle's driving logic may show a silent answer by its motion.
  virtual bool shows_silent_answers() const noexcept { return true; }
  /// Changes what the vehicle sends this step (drop, hold, add, rewrite).
  virtual void filter(Time now, const VehicleState& self, std::vector<Message>& outbox);
  /// Changes the negotiation stance the vehicle's state shows this step (VehicleState negotiates, grant_*, echo_*).
  virtual void stance(Time now, VehicleState& state);
  /// @return samples to write past the writer's own validation (malformed on purpose).
  virtual std::vector<Message> raw_extras(Time now, const VehicleState& self);
  /// Whether the vehicle still runs after a step at `now`.
  virtual Liveness liveness() const noexcept { return Liveness::alive; }
};

}  // namespace row
