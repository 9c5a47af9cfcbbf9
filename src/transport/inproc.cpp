#include "row/transport/inproc.hpp"

#include <algorithm>
#include <utility>

namespace row::transport {

void InprocBus::deliver(const InprocBackend* sender, const Message& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (InprocBackend* member : members_) {
    if (member != sender) member->receive(message);
  }
}

void InprocBus::deliver(const InprocBackend* sender, const PeerEvent& event) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (InprocBackend* member : members_) {
    if (member != sender) member->receive(event);
  }
}

void InprocBus::join(InprocBackend* backend) {
  std::lock_guard<std::mutex> lock(mutex_);
  members_.push_back(backend);
}

void InprocBus::leave(InprocBackend* backend) {
  std::lock_guard<std::mutex> lock(mutex_);
  members_.erase(std::remove(members_.begin(), members_.end(), backend), members_.end());
}

InprocBackend::InprocBackend(const BackendConfig& config, std::shared_ptr<IncomingQueue> queue,
                             std::shared_ptr<InprocBus> bus)
    : name_(config.participant_name),
      subscribed_(topic_count, config.subscriptions.empty()),
      queue_(std::move(queue)),
      bus_(std::move(bus)) {
  for (Topic t : config.subscriptions) subscribed_[static_cast<std::size_t>(t)] = true;
  bus_->join(this);
}

InprocBackend::~InprocBackend() {
  bus_->leave(this);
  std::vector<VehicleId> lost;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    lost.swap(published_vehicles_);
  }
  // Like a DDS reader seeing NOT_ALIVE_NO_WRITERS when a participant goes away.
  for (auto& id : lost) bus_->deliver(this, PeerEvent{std::move(id), false});
}

Status InprocBackend::write(const Message& message) {
  if (const auto* state = std::get_if<VehicleState>(&message)) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (std::find(published_vehicles_.begin(), published_vehicles_.end(), state->id) == published_vehicles_.end()) {
      published_vehicles_.push_back(state->id);
    }
  }
  bus_->deliver(this, message);
  return Status::ok;
}

void InprocBackend::receive(const Message& message) {
  if (!subscribed_[static_cast<std::size_t>(topic_of(message))]) return;
  if (const auto* state = std::get_if<VehicleState>(&message)) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (std::find(seen_vehicles_.begin(), seen_vehicles_.end(), state->id) == seen_vehicles_.end()) {
      seen_vehicles_.push_back(state->id);
      queue_->push(PeerEvent{state->id, true});
    }
  }
  queue_->push(message);
}

void InprocBackend::receive(const PeerEvent& event) {
  if (!subscribed_[static_cast<std::size_t>(Topic::vehicle_state)]) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    seen_vehicles_.erase(std::remove(seen_vehicles_.begin(), seen_vehicles_.end(), event.peer), seen_vehicles_.end());
  }
  queue_->push(event);
}

}  // namespace row::transport
