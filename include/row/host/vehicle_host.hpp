#pragma once
/// @file
/// @brief The sans-I/O vehicle host: one Vehicle with its fault agent, what it perceives of the others and the
/// channel at its seam. Every runner drives a vehicle through it: the in-process world (sim::World), the lockstep
/// and the real-time runners of a `row vehicle` process (fleet::LockstepVehicle). A runner hands it the samples that
/// arrived and the time, and gets back what the vehicle sends; the host reads no clock, does no I/O and starts no
/// thread, as ngtcp2's connection takes packets and the time and returns packets and its expiry.
///
/// A step, as every runner takes it:
///   1. hear(now, arrived): every sample that arrived for the step that starts at `now`;
///   2. step(now, dt): the vehicle decides on what it heard and moves to now + dt;
///   3. the runner sends step().sent (stamped `now`), step().raw past its writer's validation, and the vehicle's
///      state (stamped now + dt); next_deadline() is when the next step is due.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "row/protocol/channel_faults.hpp"
#include "row/vehicle/vehicle.hpp"

namespace row {

/// What one step of a host produced.
struct HostStep {
  std::vector<Message> sent;  ///< the vehicle's messages, stamped with the step's start; empty when it is not alive
  std::vector<Message> raw;   ///< samples its fault agent wrote past the writer's validation (malformed on purpose)
  bool alive = true;          ///< false: crashed or frozen by its fault agent; it steps and sends no more
};

class VehicleHost {
 public:
  /// @param rng the vehicle's own stream (responder draws).
  /// @param faults the channel faults at this vehicle's seam (none: a clean channel); the channel draws from
  ///        `channel_seed` and delays by whole steps of `step`.
  VehicleHost(const VehicleSetup& setup, const Params& params, Rng rng, const ChannelFaults& faults = {},
              std::uint64_t channel_seed = 0, Duration step = {});
  ~VehicleHost();
  VehicleHost(VehicleHost&&) noexcept;
  VehicleHost& operator=(VehicleHost&&) noexcept;

  const VehicleId& id() const noexcept { return vehicle_->setup().id; }

  /// Makes `s` known past the channel: a state the vehicle holds before the run (the initial states).
  void know(const VehicleState& s);
  /// The transport reported `peer`'s state stream lost: its state stays, marked lost, until the next one.
  void lose(const VehicleId& peer);

  /// @brief Files what arrived for the step that starts at `now`. The vehicle's own samples are dropped; the others,
  /// in canonical order (canonical_less), pass the channel when it has faults and `through_channel` is set (a runner
  /// clears it for the initial states, which the vehicle knows before the run), and what comes out is heard: a
  /// state replaces the sender's in the perception, every other message waits in the inbox for the next step.
  void hear(Time now, const std::vector<Message>& arrived, bool through_channel = true);

  /// @brief Steps the vehicle from `now` to now + dt on its perception and the inbox hear() filled, which it empties.
  const HostStep& step(Time now, Duration dt) { return step(now, dt, perceived_); }
  /// The same on a perception the runner keeps for every vehicle at once (the in-process world on a clean channel,
  /// where every vehicle perceives the same states: one copy, one lane index).
  const HostStep& step(Time now, Duration dt, const Perception& shared);
  /// @return when the next step is due: the end of the last step (0 before the first).
  Time next_deadline() const noexcept { return next_; }

  const Vehicle& vehicle() const noexcept { return *vehicle_; }
  Vehicle& vehicle() noexcept { return *vehicle_; }
  Liveness liveness() const noexcept { return vehicle_->liveness(); }
  const Perception& perceived() const noexcept { return perceived_; }
  /// The channel's counts, or null on a clean channel.
  const ChannelStats* channel_stats() const noexcept { return channel_ ? &channel_->stats() : nullptr; }

 private:
  void file(const Message& m);  // heard: a state into the perception, anything else into the inbox
  static void drop_repeats(std::vector<Message>& sent);  // the first of identical messages of a step, only

  std::unique_ptr<FaultAgent> fault_;  // before vehicle_, which uses it
  std::unique_ptr<Vehicle> vehicle_;   // on the heap: its address stays when the host moves
  std::optional<FaultyChannel> channel_;
  Perception perceived_;
  std::vector<Message> inbox_;
  std::vector<Message> sorted_;  // scratch of hear()
  std::vector<Message> heard_;   // scratch of hear()
  HostStep out_;
  Time next_{};
};

}  // namespace row
