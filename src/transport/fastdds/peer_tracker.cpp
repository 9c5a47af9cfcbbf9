#include "peer_tracker.hpp"

namespace row::transport::fastdds {

bool PeerTracker::on_sample(const HandleKey& instance, const HandleKey& writer, const VehicleId& id) {
  Instance& entry = instances_[instance];
  entry.id = id;
  entry.writers.insert(writer);
  const bool was_alive = entry.alive;
  entry.alive = true;
  return !was_alive;
}

std::optional<VehicleId> PeerTracker::on_instance_not_alive(const HandleKey& instance) {
  auto it = instances_.find(instance);
  if (it == instances_.end() || !it->second.alive) return std::nullopt;
  it->second.alive = false;
  it->second.writers.clear();
  return it->second.id;
}

std::vector<VehicleId> PeerTracker::on_writer_lost(const HandleKey& writer) {
  std::vector<VehicleId> lost;
  for (auto& [key, entry] : instances_) {
    if (entry.writers.erase(writer) == 0) continue;
    if (entry.writers.empty() && entry.alive) {
      entry.alive = false;
      lost.push_back(entry.id);
    }
  }
  return lost;
}

bool PeerTracker::alive(const HandleKey& instance) const {
  auto it = instances_.find(instance);
  return it != instances_.end() && it->second.alive;
}

}  // namespace row::transport::fastdds
