#include "writer_partitions.hpp"

#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <cstring>
#include <utility>

namespace row::transport::fastdds {
namespace rtps = eprosima::fastrtps::rtps;

namespace {

/// @return the 16 GUID bytes, laid out as Fast DDS lays out the instance handle of a writer.
HandleKey key_of(const rtps::GUID_t& guid) {
  const rtps::InstanceHandle_t handle{guid};
  HandleKey key{};
  const rtps::octet* bytes = handle.value;
  std::memcpy(key.data(), bytes, key.size());
  return key;
}

}  // namespace

void WriterPartitions::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* /*participant*/,
                                              rtps::WriterDiscoveryInfo&& info) {
  const HandleKey key = key_of(info.info.guid());
  std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
    partitions_.erase(key);
    return;
  }
  const std::vector<std::string> names = info.info.m_qos.m_partition.names();
  partitions_[key] = names.size() == 1 ? names.front() : std::string{};
}

std::string WriterPartitions::of(const HandleKey& writer) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = partitions_.find(writer);
  return it == partitions_.end() ? std::string{} : it->second;
}

}  // namespace row::transport::fastdds
