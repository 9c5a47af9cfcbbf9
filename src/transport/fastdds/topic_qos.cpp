#include "topic_qos.hpp"

#include <algorithm>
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

/// @return the keep-last depth of `wanted` (at least 1).
std::int32_t depth_of(const TopicQos& wanted) { return wanted.depth > 0 ? wanted.depth : 1; }

/// The settings writer and reader QoS share (both types have the same policy accessors); `depth` per instance.
template <typename Qos>
void apply_common(Qos& qos, const TopicQos& wanted, const BackendConfig& config, std::int32_t depth) {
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
  const TopicQos wanted = qos_of(topic);
  // A reliable volatile writer would keep at least writer_repair_depth samples per instance, so that a sample lost
  // on the way is still repaired after the writer wrote the next one (with keep-last 1, Fast DDS answers the repair
  // request with a gap and the reader never sees that sample: a lockstep vehicle then waits forever for it).
  // Every topic of qos_of is transient-local, so every writer keeps the topic's depth (late joiners get only that
  // many).
  const std::int32_t depth =
      wanted.reliable && !wanted.transient_local ? std::max(depth_of(wanted), writer_repair_depth) : depth_of(wanted);
  apply_common(qos, wanted, config, depth);
  use_xcdr1(qos.representation());
  qos.reliable_writer_qos().times.heartbeatPeriod = to_duration(std::chrono::milliseconds{heartbeat_period_ms});
  qos.reliable_writer_qos().times.nackResponseDelay = to_duration(std::chrono::milliseconds{1});
  if (topic == Topic::vehicle_state) {
    // What peers of other vendors (Cyclone DDS) track. Fast DDS requires announcement_period < lease_duration;
    // four assertions per lease survive a lost one.
    qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = to_duration(config.liveliness_lease);
    qos.liveliness().announcement_period = to_duration(config.liveliness_lease / 4);
    // Offered so that the peers' watch readers (watch_reader_qos) match: at most one lease between two states.
    qos.deadline().period = to_duration(config.liveliness_lease);
  }
  return qos;
}

dds::DataReaderQos reader_qos(Topic topic, const BackendConfig& config) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  const TopicQos wanted = reader_qos_of(topic, config);  // best effort for vehicle_state when asked
  apply_common(qos, wanted, config, depth_of(wanted));
  use_xcdr1(qos.type_consistency().representation);
  qos.reliable_reader_qos().times.heartbeatResponseDelay = to_duration(std::chrono::milliseconds{1});
  if (topic == Topic::vehicle_state) {
    // Fast DDS tracks a writer's liveliness with the reader's lease, and only when that lease is finite. A writer
    // matches when its lease is at most this one: peers are expected to share liveliness_lease.
    qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = to_duration(config.liveliness_lease);
  }
  return qos;
}

dds::DataReaderQos watch_reader_qos(const BackendConfig& config) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;  // no acknowledgements: it only watches
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  qos.resource_limits().max_instances = config.max_instances;
  qos.resource_limits().max_samples_per_instance = 1;
  qos.resource_limits().max_samples = config.max_instances;
  qos.resource_limits().allocated_samples = 1;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  qos.data_sharing().off();
  use_xcdr1(qos.type_consistency().representation);
  qos.deadline().period = to_duration(config.liveliness_lease);
  return qos;
}

}  // namespace row::transport::fastdds
