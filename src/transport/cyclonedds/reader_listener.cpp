#include "cyclonedds/reader_listener.hpp"

#include <array>
#include <utility>

#include "cyclonedds/wire_conversion.hpp"

namespace row::transport::cyclonedds {
namespace {

/// Samples taken per dds_take call.
constexpr std::size_t take_batch = 32;

/// @brief The C callback: forwards to the ReaderListener passed as the listener argument.
void data_available_callback(dds_entity_t reader, void* arg) {
  static_cast<ReaderListener*>(arg)->on_data_available(reader);
}

/// @return true when the sample says its instance has no live writer any more or was disposed.
bool instance_gone(const dds_sample_info_t& info) noexcept {
  return info.instance_state == DDS_NOT_ALIVE_NO_WRITERS_INSTANCE_STATE ||
         info.instance_state == DDS_NOT_ALIVE_DISPOSED_INSTANCE_STATE;
}

/// @return the writer's one partition name, or "" when it offers none or several (or is unknown).
std::string only_partition(dds_entity_t reader, dds_instance_handle_t writer) {
  std::string name;
  dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, writer);
  if (endpoint == nullptr) {
    return name;
  }
  uint32_t n = 0;
  char** names = nullptr;
  if (endpoint->qos != nullptr && dds_qget_partition(endpoint->qos, &n, &names)) {
    if (n == 1 && names[0] != nullptr) {
      name = names[0];
    }
    for (uint32_t i = 0; i < n; ++i) {
      dds_free(names[i]);
    }
    dds_free(names);
  }
  dds_builtintopic_free_endpoint(endpoint);
  return name;
}

}  // namespace

ReaderListener::ReaderListener(Topic topic, std::shared_ptr<IncomingQueue> queue, bool partitioned) noexcept
    : topic_{topic}, queue_{std::move(queue)}, partitioned_{partitioned} {}

ReaderListener::ReaderListener(std::shared_ptr<IncomingQueue> queue, bool partitioned, SegmentPeers* peers,
                               std::int32_t segment) noexcept
    : topic_{Topic::vehicle_state},
      queue_{std::move(queue)},
      partitioned_{partitioned},
      peers_{peers},
      segment_{segment} {}

std::optional<std::string> ReaderListener::partition_of(dds_entity_t reader, const dds_sample_info_t& info) {
  if (!partitioned_) {
    return std::nullopt;
  }
  const std::lock_guard<std::mutex> lock{partition_mutex_};
  auto it = writer_partitions_.find(info.publication_handle);
  if (it == writer_partitions_.end()) {
    std::string name = only_partition(reader, info.publication_handle);
    if (name.empty()) {
      return name;  // not cached: a writer not (yet) known is looked up again next time
    }
    it = writer_partitions_.emplace(info.publication_handle, std::move(name)).first;
  }
  return it->second;
}

dds_listener_t* ReaderListener::make_dds_listener() noexcept {
  dds_listener_t* listener = dds_create_listener(this);
  if (listener != nullptr) {
    dds_lset_data_available(listener, data_available_callback);
  }
  return listener;
}

void ReaderListener::on_data_available(dds_entity_t reader) noexcept {
  std::array<void*, take_batch> samples{};
  std::array<dds_sample_info_t, take_batch> infos{};
  for (;;) {
    samples[0] = nullptr;  // null first pointer: Cyclone lends its own buffers
    const dds_return_t n = dds_take(reader, samples.data(), infos.data(), take_batch, take_batch);
    if (n <= 0) {
      return;
    }
    const auto count = static_cast<std::size_t>(n);
    for (std::size_t i = 0; i < count; ++i) {
      try {
        handle(reader, samples[i], infos[i]);
      } catch (...) {
        // Out of memory while converting or queueing: drop this sample, never unwind into Cyclone's C code.
      }
    }
    dds_return_loan(reader, samples.data(), n);
    if (count < take_batch) {
      return;
    }
  }
}

void ReaderListener::handle(dds_entity_t reader, const void* sample, const dds_sample_info_t& info) {
  if (topic_ == Topic::vehicle_state) {
    handle_vehicle_state(reader, sample, info);
  } else if (info.valid_data) {
    queue_->push(message_from_sample(topic_, sample), partition_of(reader, info));
  }
}

void ReaderListener::handle_vehicle_state(dds_entity_t reader, const void* sample, const dds_sample_info_t& info) {
  VehicleId id = vehicle_state_key(sample);
  const std::lock_guard<std::mutex> lock{mutex_};
  if (info.valid_data) {
    if (alive_peers_.insert(id).second) {
      if (peers_ != nullptr) {
        peers_->report(segment_, id, true);
      } else {
        queue_->push(PeerEvent{id, true});
      }
    }
    queue_->push(message_from_sample(topic_, sample), partition_of(reader, info));
  }
  if (instance_gone(info) && alive_peers_.erase(id) > 0) {
    if (peers_ != nullptr) {
      peers_->report(segment_, id, false);
    } else {
      queue_->push(PeerEvent{std::move(id), false});
    }
  }
}

}  // namespace row::transport::cyclonedds
