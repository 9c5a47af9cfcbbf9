#pragma once
/// @file
/// @brief The in-process backend: every backend joined to one InprocBus hears every other (and itself not), with
/// the same per-writer ordering and keyed-state semantics as the DDS backends. Used by tests and experiments.

#include <memory>
#include <mutex>
#include <vector>

#include "row/transport/backend.hpp"

namespace row::transport {

class InprocBackend;

/// A broadcast medium shared by in-process backends. Thread-safe.
class InprocBus {
 public:
  /// Delivers `message` to every joined backend's queue except the sender's (and only to those subscribed).
  void deliver(const InprocBackend* sender, const Message& message);
  /// Delivers a peer event to every joined backend except the sender.
  void deliver(const InprocBackend* sender, const PeerEvent& event);
  void join(InprocBackend* backend);
  void leave(InprocBackend* backend);

 private:
  std::mutex mutex_;
  std::vector<InprocBackend*> members_;
};

class InprocBackend final : public Backend {
 public:
  InprocBackend(const BackendConfig& config, std::shared_ptr<IncomingQueue> queue, std::shared_ptr<InprocBus> bus);
  ~InprocBackend() override;
  Status write(const Message& message) override;
  const char* vendor() const noexcept override { return "inproc"; }

  /// Called by the bus: enqueue if subscribed to the message's topic. The first state of a vehicle is preceded by
  /// PeerEvent{alive=true}, as a DDS reader sees a new instance.
  void receive(const Message& message);
  /// Called by the bus when a member leaves: enqueue the loss of each vehicle it wrote state for.
  void receive(const PeerEvent& event);
  const std::string& name() const noexcept { return name_; }

 private:
  std::string name_;
  std::vector<bool> subscribed_;
  std::shared_ptr<IncomingQueue> queue_;
  std::shared_ptr<InprocBus> bus_;
  std::vector<VehicleId> published_vehicles_;  // vehicle ids this backend wrote state for (reported lost on leave)
  std::vector<VehicleId> seen_vehicles_;       // vehicle ids this backend's reader has seen alive
  std::mutex mutex_;
};

}  // namespace row::transport
