#pragma once
/// @file
/// @brief What a reader's DATA_AVAILABLE listener does: take every sample, convert it, push it to the queue, and on
/// vehicle_state turn instance life-cycle into PeerEvents.
///
/// Peer events (vehicle_state only), per vehicle id (the instance key):
/// - the first valid sample of an id not currently alive is preceded by PeerEvent{id, true};
/// - a sample (valid or not) whose instance state is NOT_ALIVE_NO_WRITERS or NOT_ALIVE_DISPOSED is followed by
///   PeerEvent{id, false} if the id was alive. NO_WRITERS comes when the peer's writer liveliness lease expires (a
///   killed or frozen process) and DISPOSED when it deletes its writer (a clean exit).
/// So alive/lost events of one id alternate, starting with alive, as those of the inproc backend do.
///
/// A road segment's reader (BackendConfig::segment_length_m) reports these per-segment events to SegmentPeers, which
/// pushes one event per peer across the segments read.
///
/// With partitions in use (BackendConfig::partition), each message is pushed with the partition of its writer,
/// looked up once per writer (dds_get_matched_publication_data) and cached by publication handle.

#include <dds/dds.h>

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "row/transport/backend.hpp"
#include "row/transport/segments.hpp"

namespace row::transport::cyclonedds {

/// @brief The per-reader state a listener callback needs. Must outlive its reader (the backend deletes the
/// participant, which waits for running callbacks, before destroying these).
class ReaderListener {
 public:
  /// @param partitioned whether to push each message with its writer's partition (Received::partition).
  ReaderListener(Topic topic, std::shared_ptr<IncomingQueue> queue, bool partitioned = false) noexcept;
  /// @brief The listener of the vehicle_state reader of road segment `segment`: its peer events go through `peers`
  /// (which pushes one event per peer whatever the number of segments that hear it), not straight to the queue.
  /// `peers` must outlive the reader.
  ReaderListener(std::shared_ptr<IncomingQueue> queue, bool partitioned, SegmentPeers* peers,
                 std::int32_t segment) noexcept;

  /// @brief Takes every available sample of `reader` (loaned, no copies but the conversion) and pushes the messages
  /// and peer events. Called on Cyclone's delivery threads; never throws (an allocation failure drops the sample).
  void on_data_available(dds_entity_t reader) noexcept;

  /// @return a Cyclone listener whose DATA_AVAILABLE calls this->on_data_available, or null when Cyclone cannot
  ///         allocate. The caller deletes it (dds_delete_listener) after creating the reader.
  dds_listener_t* make_dds_listener() noexcept;

 private:
  /// @brief Handles one taken sample.
  void handle(dds_entity_t reader, const void* sample, const dds_sample_info_t& info);
  /// @brief Handles one vehicle_state sample: PeerEvents around the message.
  void handle_vehicle_state(dds_entity_t reader, const void* sample, const dds_sample_info_t& info);
  /// @return the partition a sample's writer publishes in (its one name, or "" for none or several); std::nullopt
  ///         when this listener does not use partitions.
  std::optional<std::string> partition_of(dds_entity_t reader, const dds_sample_info_t& info);

  Topic topic_;
  std::shared_ptr<IncomingQueue> queue_;
  std::mutex mutex_;                 // guards alive_peers_ (callbacks may run on more than one Cyclone thread)
  std::set<VehicleId> alive_peers_;  // vehicle ids announced alive and not lost since
  bool partitioned_ = false;
  SegmentPeers* peers_ = nullptr;  // not null: a segment's reader; its peer events are aggregated there
  std::int32_t segment_ = 0;
  std::mutex partition_mutex_;                                      // guards writer_partitions_
  std::map<dds_instance_handle_t, std::string> writer_partitions_;  // publication handle -> its partition
};

}  // namespace row::transport::cyclonedds
