#pragma once
/// @file
/// @brief The DDS partition of each remote writer a participant discovered, for the sender check of partitioned
/// backends (BackendConfig::partition, Refusal::wrong_partition).
///
/// Fast DDS 2.9.1 does not implement DataReader::get_matched_publication_data (it returns RETCODE_UNSUPPORTED), so
/// the partitions are taken from the participant's discovery callback, which Fast DDS calls when it adds a writer's
/// proxy, before it pairs that writer with the local readers: a sample never arrives from a writer not yet here.

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <string>

#include "peer_tracker.hpp"

namespace row::transport::fastdds {

/// Writer GUID -> its one partition name ("" for none or several). Thread-safe.
class WriterPartitions final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// Records, updates or forgets a remote writer (called on Fast DDS's discovery thread).
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;

  /// @return the partition of the writer with the GUID bytes `writer`, or "" when it is unknown or has no single
  ///         partition. Allocates (a copy of the name).
  std::string of(const HandleKey& writer) const;

 private:
  mutable std::mutex mutex_;
  std::map<HandleKey, std::string> partitions_;
};

}  // namespace row::transport::fastdds
