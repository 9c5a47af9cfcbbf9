#pragma once
/// @file
/// @brief Which peers' vehicle_state instances are alive, from what the reader sees: samples, dispose/unregister
/// notifications and lost writers. Pure bookkeeping (no DDS type, no clock); the reader listener feeds it.
///
/// Fast DDS 2.9 marks an instance NOT_ALIVE_NO_WRITERS when its writer loses liveliness or leaves, but it queues
/// no sample for that change, so the listener never sees an invalid sample then. The tracker therefore remembers
/// which writers wrote each instance and reports the instance lost when the last of them is gone, or when the
/// instance itself went silent (a missed deadline) or was disposed.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "row/protocol/messages.hpp"

namespace row::transport::fastdds {

/// The 16 bytes of a DDS instance handle or of a writer's GUID, as an ordered key.
using HandleKey = std::array<std::uint8_t, 16>;

/// Not thread-safe: the owner serialises the calls.
class PeerTracker {
 public:
  /// @brief A valid sample of instance `instance`, written by `writer`, carries vehicle `id`.
  /// @return true when the instance was not alive before (new, or back after a loss): report PeerEvent{id, true}
  ///         before delivering the sample.
  bool on_sample(const HandleKey& instance, const HandleKey& writer, const VehicleId& id);

  /// @brief The instance went silent (a missed deadline) or was disposed or unregistered (an invalid sample with a
  /// not-alive state). Its writers are forgotten: the next sample makes it alive again.
  /// @return the instance's vehicle id when it was alive until now (report PeerEvent{id, false}), else nothing.
  std::optional<VehicleId> on_instance_not_alive(const HandleKey& instance);

  /// @brief `writer` lost its liveliness or left.
  /// @return the vehicles that have no alive writer left and were alive until now, in key order.
  std::vector<VehicleId> on_writer_lost(const HandleKey& writer);

  /// @return whether vehicle instance `instance` is currently alive.
  bool alive(const HandleKey& instance) const;

 private:
  struct Instance {
    VehicleId id;
    std::set<HandleKey> writers;  // writers that wrote it and are not known to be lost
    bool alive = false;
  };
  std::map<HandleKey, Instance> instances_;
};

}  // namespace row::transport::fastdds
