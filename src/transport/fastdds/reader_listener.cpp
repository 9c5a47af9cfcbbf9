#include "reader_listener.hpp"

#include <cstring>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <utility>

#include "wire_conversion.hpp"

namespace row::transport::fastdds {
namespace dds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

/// @return the 16 bytes of a handle (an instance's key hash or a writer's GUID) as a tracker key.
HandleKey key_of(const dds::InstanceHandle_t& handle) {
  HandleKey key{};
  const eprosima::fastrtps::rtps::octet* bytes = handle.value;
  std::memcpy(key.data(), bytes, key.size());
  return key;
}

}  // namespace

ReaderListener::ReaderListener(Topic topic, const eprosima::fastrtps::rtps::GuidPrefix_t& own,
                               std::shared_ptr<IncomingQueue> queue, const WriterPartitions* partitions)
    : topic_(topic), own_(own), queue_(std::move(queue)), partitions_(partitions) {}

ReaderListener::ReaderListener(const eprosima::fastrtps::rtps::GuidPrefix_t& own, std::shared_ptr<IncomingQueue> queue,
                               const WriterPartitions* partitions, SegmentPeers* segments, std::int32_t segment)
    : topic_(Topic::vehicle_state),
      own_(own),
      queue_(std::move(queue)),
      partitions_(partitions),
      segments_(segments),
      segment_(segment) {}

void ReaderListener::report(VehicleId id, bool alive) {
  if (segments_ != nullptr) {
    segments_->report(segment_, id, alive);
  } else {
    queue_->push(PeerEvent{std::move(id), alive});
  }
}

std::optional<std::string> ReaderListener::partition_of(const dds::InstanceHandle_t& publication) const {
  if (partitions_ == nullptr) return std::nullopt;
  return partitions_->of(key_of(publication));
}

dds::StatusMask ReaderListener::status_mask() const {
  if (topic_ != Topic::vehicle_state) return dds::StatusMask::data_available();
  return dds::StatusMask::data_available()
         << dds::StatusMask::liveliness_changed() << dds::StatusMask::subscription_matched();
}

dds::StatusMask ReaderListener::watch_status_mask() { return dds::StatusMask::requested_deadline_missed(); }

bool ReaderListener::from_self(const dds::InstanceHandle_t& publication) const {
  return eprosima::fastrtps::rtps::iHandle2GUID(publication).guidPrefix == own_;
}

template <typename Wire>
void ReaderListener::drain(dds::DataReader& reader) {
  Wire sample;
  dds::SampleInfo info;
  while (reader.take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
    if (!info.valid_data || from_self(info.publication_handle)) continue;
    queue_->push(Message{from_wire(sample)}, partition_of(info.publication_handle));
  }
}

void ReaderListener::drain_vehicle_state(dds::DataReader& reader) {
  wire::VehicleState sample;
  dds::SampleInfo info;
  while (reader.take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
    if (from_self(info.publication_handle)) continue;
    const HandleKey instance = key_of(info.instance_handle);
    if (!info.valid_data) {
      if (info.instance_state != dds::ALIVE_INSTANCE_STATE) instance_lost(info.instance_handle);
      continue;
    }
    VehicleState state = from_wire(sample);
    if (peers_.on_sample(instance, key_of(info.publication_handle), state.id)) {
      report(state.id, true);
    }
    queue_->push(Message{std::move(state)}, partition_of(info.publication_handle));
  }
}

void ReaderListener::on_data_available(dds::DataReader* reader) {
  if (reader == nullptr) return;
  std::lock_guard<std::mutex> lock(mutex_);
  switch (topic_) {
    case Topic::vehicle_state: drain_vehicle_state(*reader); break;
    case Topic::merge_intent: drain<wire::MergeIntent>(*reader); break;
    case Topic::merge_request: drain<wire::MergeRequest>(*reader); break;
    case Topic::merge_response: drain<wire::MergeResponse>(*reader); break;
    case Topic::merge_status: drain<wire::MergeStatus>(*reader); break;
    case Topic::clock_tick: drain<wire::ClockTick>(*reader); break;
    case Topic::step_report: drain<wire::StepReport>(*reader); break;
  }
}

void ReaderListener::instance_lost(const dds::InstanceHandle_t& instance) {
  if (auto lost = peers_.on_instance_not_alive(key_of(instance))) report(std::move(*lost), false);
}

void ReaderListener::writer_lost(const dds::InstanceHandle_t& writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (VehicleId& id : peers_.on_writer_lost(key_of(writer))) report(std::move(id), false);
}

void ReaderListener::on_liveliness_changed(dds::DataReader* /*reader*/, const dds::LivelinessChangedStatus& status) {
  if (topic_ == Topic::vehicle_state && status.not_alive_count_change > 0) writer_lost(status.last_publication_handle);
}

void ReaderListener::on_subscription_matched(dds::DataReader* /*reader*/, const dds::SubscriptionMatchedStatus& info) {
  if (topic_ == Topic::vehicle_state && info.current_count_change < 0) writer_lost(info.last_publication_handle);
}

void ReaderListener::on_requested_deadline_missed(dds::DataReader* /*reader*/,
                                                  const dds::RequestedDeadlineMissedStatus& status) {
  if (topic_ != Topic::vehicle_state) return;
  std::lock_guard<std::mutex> lock(mutex_);
  instance_lost(status.last_instance_handle);
}

}  // namespace row::transport::fastdds
