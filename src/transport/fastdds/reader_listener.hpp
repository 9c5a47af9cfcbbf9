#pragma once
/// @file
/// @brief The listener of one topic's reader: takes every sample, converts it and pushes it into the queue. On
/// vehicle_state it also turns into PeerEvents what shows a peer's state stream stopping: a missed deadline on the
/// watch reader, a writer that left or lost its liveliness, a disposed or unregistered instance.

#include <cstdint>
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <memory>
#include <mutex>

#include "peer_tracker.hpp"
#include "row/transport/backend.hpp"
#include "row/transport/segments.hpp"
#include "writer_partitions.hpp"

namespace row::transport::fastdds {

/// Called by Fast DDS threads (receive and event threads); the callbacks serialise on an internal mutex, so a
/// PeerEvent{id, true} always precedes the first state of that peer in the queue and a loss is reported once.
class ReaderListener final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  /// @param topic the topic of the reader this listener is attached to.
  /// @param own the GUID prefix of the backend's own participant: its samples are not delivered.
  /// @param queue where decoded samples and peer events go; not null.
  /// @param partitions when not null (a partitioned backend), each message is pushed with its writer's partition.
  ReaderListener(Topic topic, const eprosima::fastrtps::rtps::GuidPrefix_t& own, std::shared_ptr<IncomingQueue> queue,
                 const WriterPartitions* partitions = nullptr);
  /// @brief The listener of the vehicle_state readers of road segment `segment` (BackendConfig::segment_length_m):
  /// as above, but its peer events go through `segments` (one event per peer across the segments read), not straight
  /// to the queue. `segments` must outlive this listener's readers.
  ReaderListener(const eprosima::fastrtps::rtps::GuidPrefix_t& own, std::shared_ptr<IncomingQueue> queue,
                 const WriterPartitions* partitions, SegmentPeers* segments, std::int32_t segment);

  /// Takes every available sample (valid ones are pushed; on vehicle_state, dispose/unregister become losses).
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  /// vehicle_state: a writer that lost its liveliness loses every vehicle it alone wrote (in Fast DDS 2.9.1 only
  /// when no other writer is heard, see topic_qos.hpp).
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader* reader,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;
  /// vehicle_state: a writer that left (its backend closed, or its participant's lease expired) loses its vehicles.
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;
  /// vehicle_state watch reader: no state of that vehicle for a whole lease. This is how the backend finds a peer
  /// that was killed or froze; the next state reports it alive again.
  void on_requested_deadline_missed(eprosima::fastdds::dds::DataReader* reader,
                                    const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& status) override;

  /// @return the status mask the reader should be created with for this listener's topic.
  eprosima::fastdds::dds::StatusMask status_mask() const;
  /// @return the status mask of the vehicle_state watch reader, which this listener serves too.
  static eprosima::fastdds::dds::StatusMask watch_status_mask();

 private:
  /// Takes and delivers every sample of a topic whose wire type is `Wire`.
  template <typename Wire>
  void drain(eprosima::fastdds::dds::DataReader& reader);
  /// Takes and delivers the vehicle_state samples, with the peer bookkeeping.
  void drain_vehicle_state(eprosima::fastdds::dds::DataReader& reader);
  /// @return true when `publication` is a writer of this backend's own participant.
  bool from_self(const eprosima::fastdds::dds::InstanceHandle_t& publication) const;
  /// @return the partition of the writer of a sample (Received::partition).
  std::optional<std::string> partition_of(const eprosima::fastdds::dds::InstanceHandle_t& publication) const;
  /// Pushes PeerEvent{id, alive}, or reports it to segments_ when this is a segment's listener.
  void report(VehicleId id, bool alive);
  /// Reports every vehicle that `writer` alone kept alive as lost.
  void writer_lost(const eprosima::fastdds::dds::InstanceHandle_t& writer);
  /// Reports the vehicle of `instance` lost if it was alive (the caller holds mutex_).
  void instance_lost(const eprosima::fastdds::dds::InstanceHandle_t& instance);

  Topic topic_;
  eprosima::fastrtps::rtps::GuidPrefix_t own_;
  std::shared_ptr<IncomingQueue> queue_;
  const WriterPartitions* partitions_;  // the backend's, outlives this listener; null: no partitions
  std::mutex mutex_;   // serialises the callbacks (taken before the queue's own lock, never the other way round)
  PeerTracker peers_;  // vehicle_state only
  SegmentPeers* segments_ = nullptr;  // not null: a road segment's listener
  std::int32_t segment_ = 0;
};

}  // namespace row::transport::fastdds
