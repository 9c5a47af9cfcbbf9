#include "topic_qos.hpp"

#include <chrono>
#include <cstdint>

#include "duration.hpp"

namespace row::transport::fastdds {
namespace dds = eprosima::fastdds::dds;
namespace {

/// Sets XCDR1 as the only data representation.
void use_xcdr1(dds::DataRepresentationQosPolicy& representation) {
  representation.m_value.clear();
  representation.m_value.push_back(dds::XCDR_DATA_REPRESENTATION);
}

/// The settings writer and reader QoS share (both types have the same policy accessors).
template <typename Qos>
void apply_common(Qos& qos, Topic topic, const BackendConfig& config) {
  const TopicQos wanted = qos_of(topic);
  const std::int32_t depth = wanted.depth > 0 ? wanted.depth : 1;
  qos.reliability().kind = wanted.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = wanted.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  qos.resource_limits().max_instances = config.max_instances;
  qos.resource_limits().max_samples_per_instance = depth;
  qos.resource_limits().max_samples = config.max_instances * depth;
  qos.resource_limits().allocated_samples = depth;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  qos.data_sharing().off();
}

}  // namespace

dds::DataWriterQos writer_qos(Topic topic, const BackendConfig& config) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  apply_common(qos, topic, config);
  use_xcdr1(qos.representation());
  qos.reliable_writer_qos().times.heartbeatPeriod = to_duration(std::chrono::milliseconds{heartbeat_period_ms});
  qos.reliable_writer_qos().times.nackResponseDelay = to_duration(std::chrono::milliseconds{1});
  if (topic == Topic::vehicle_state) {
    // What peers of other vendors (Cyclone DDS) track. Fast DDS requires announcement_period < lease_duration;
    // four assertions per lease survive a lost one.
    qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = to_duration(config.liveliness_lease);
    qos.liveliness().announcement_period = to_duration(config.liveliness_lease / 4);
  }
  return qos;
}

dds::DataReaderQos reader_qos(Topic topic, const BackendConfig& config) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  apply_common(qos, topic, config);
  use_xcdr1(qos.type_consistency().representation);
  qos.reliable_reader_qos().times.heartbeatResponseDelay = to_duration(std::chrono::milliseconds{1});
  // The reader keeps Fast DDS's default liveliness: AUTOMATIC with an infinite lease. It matches a writer of any
  // lease, and Fast DDS then does not track writer liveliness on this reader at all (see topic_qos.hpp).
  return qos;
}

}  // namespace row::transport::fastdds
