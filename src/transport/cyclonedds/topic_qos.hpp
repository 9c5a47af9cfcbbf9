#pragma once
/// @file
/// @brief The project's QoS (row::transport::qos_of and BackendConfig) as Cyclone QoS objects.
///
/// | project                      | Cyclone                                                               |
/// |------------------------------|-----------------------------------------------------------------------|
/// | TopicQos::reliable           | RELIABILITY RELIABLE (max blocking 100 ms) / BEST_EFFORT              |
/// | TopicQos::transient_local    | DURABILITY TRANSIENT_LOCAL / VOLATILE                                 |
/// | TopicQos::depth              | HISTORY KEEP_LAST depth; RESOURCE_LIMITS max_samples_per_instance     |
/// | BackendConfig::max_instances | RESOURCE_LIMITS max_instances (max_samples unlimited)                 |
/// | best_effort_state            | vehicle_state readers: reader_qos_of (BEST_EFFORT, VOLATILE, depth 1) |
/// | liveliness_lease             | vehicle_state writers: LIVELINESS AUTOMATIC, lease                    |
/// | (the inproc semantics)       | IGNORELOCAL PARTICIPANT: a backend does not hear its own samples      |
/// | BackendConfig::partition     | writers: PARTITION {partition}; readers: PARTITION {"*"}              |
/// | segment_length_m > 0        | vehicle_state: one writer per segment written, PARTITION {s<k>.<id>}; |
/// |                              | one reader per segment read, PARTITION {s<j>, s<j>.*} (segments.hpp)  |
/// | BackendConfig::security      | participant: the dds.sec.* properties, builtin plugins, file: URIs    |
///
/// Readers request the default LIVELINESS (automatic, infinite lease), which every writer's offer satisfies: peers
/// configured with different leases still match. Writers keep Cyclone's default autodispose on deletion, so a peer
/// that closes cleanly is seen as NOT_ALIVE_DISPOSED at once.

#include <dds/dds.h>

#include <cstdint>
#include <memory>

#include "row/transport/backend.hpp"

namespace row::transport::cyclonedds {

/// Deletes a dds_qos_t.
struct QosDeleter {
  void operator()(dds_qos_t* qos) const noexcept { dds_delete_qos(qos); }
};
/// An owned Cyclone QoS object.
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

/// @return the QoS of topic `t`'s DDS topic (reliability, durability, history, resource limits); null only when
///         Cyclone cannot allocate. Allocates; thread-safe.
QosPtr make_topic_qos(Topic t, const BackendConfig& config);

/// @return the QoS of topic `t`'s writer: the topic QoS plus liveliness (vehicle_state) and ignore-local; null only
///         when Cyclone cannot allocate. Allocates; thread-safe.
QosPtr make_writer_qos(Topic t, const BackendConfig& config);

/// @return the QoS of topic `t`'s reader: the topic QoS plus ignore-local; null only when Cyclone cannot allocate.
///         Allocates; thread-safe.
QosPtr make_reader_qos(Topic t, const BackendConfig& config);

/// @return the QoS of the vehicle_state writer of road segment `k` (BackendConfig::segment_length_m): the writer QoS
///         with PARTITION {segment_writer_partition(k, config.partition)} and no liveliness lease (the .cpp says
///         why: a killed peer is then lost with its participant's lease, 10 s); null only when Cyclone cannot
///         allocate.
QosPtr make_segment_writer_qos(const BackendConfig& config, std::int32_t k);

/// @return the QoS of the vehicle_state reader of road segment `j`: the reader QoS with PARTITION
///         {"s<j>", "s<j>.*"} (segment_reader_partitions); null only when Cyclone cannot allocate.
QosPtr make_segment_reader_qos(const BackendConfig& config, std::int32_t j);

/// @return the participant QoS: USER_DATA carries config.participant_name (shown by Cyclone's tools); with
///         config.security, the DDS Security properties (authentication, access control, cryptography). Null only when
///         Cyclone cannot allocate. Allocates; thread-safe.
QosPtr make_participant_qos(const BackendConfig& config);

}  // namespace row::transport::cyclonedds
