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

}  // namespace

ReaderListener::ReaderListener(Topic topic, std::shared_ptr<IncomingQueue> queue) noexcept
    : topic_{topic}, queue_{std::move(queue)} {}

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
        handle(samples[i], infos[i]);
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

void ReaderListener::handle(const void* sample, const dds_sample_info_t& info) {
  if (topic_ == Topic::vehicle_state) {
    handle_vehicle_state(sample, info);
  } else if (info.valid_data) {
    queue_->push(message_from_sample(topic_, sample));
  }
}

void ReaderListener::handle_vehicle_state(const void* sample, const dds_sample_info_t& info) {
  VehicleId id = vehicle_state_key(sample);
  const std::lock_guard<std::mutex> lock{mutex_};
  if (info.valid_data) {
    if (alive_peers_.insert(id).second) {
      queue_->push(PeerEvent{id, true});
    }
    queue_->push(message_from_sample(topic_, sample));
  }
  if (instance_gone(info) && alive_peers_.erase(id) > 0) {
    queue_->push(PeerEvent{std::move(id), false});
  }
}

}  // namespace row::transport::cyclonedds
