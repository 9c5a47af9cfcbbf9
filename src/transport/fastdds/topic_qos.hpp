#pragma once
/// @file
/// @brief The project's per-topic QoS (row::transport::qos_of) expressed in Fast DDS writer and reader QoS.
///
/// Beyond qos_of(): every writer keeps the topic's depth per instance, readers that of reader_qos_of
/// (writer_repair_depth, the least depth of a reliable volatile writer, applies to no topic: qos_of makes every
/// topic transient-local), explicit ResourceLimits (max_instances from the config, depth samples per instance:
/// Fast DDS's default caps a keyed topic at 10 instances), a 20 ms reliable heartbeat (the default 3 s would stall
/// repairs past the protocol's 3 s feedback window), data sharing off (no /dev/shm segments), history memory that may
/// grow (strings are unbounded in the IDL), XCDR1 representation (the types are @final; Cyclone DDS expects XCDR1), and
/// on vehicle_state: AUTOMATIC liveliness with lease config.liveliness_lease, writer and reader alike (Fast DDS
/// tracks a writer's liveliness with the reader's lease, and only when that lease is finite; a writer matches when
/// its lease is at most the reader's), and on the writer a deadline of one lease, for the watch reader.
///
/// Why a watch reader: writer liveliness alone does not find a killed peer in Fast DDS 2.9.1. Its
/// LivelinessManager asserts every tracked AUTOMATIC writer whenever any one of them is heard from (fixed upstream in
/// 2.14.1, eProsima/Fast-DDS pull request 4501), so it reports a dead writer only when no other writer, the
/// backend's own included, is heard. A deadline is tracked per instance: the watch reader's "requested deadline
/// missed" names the vehicle whose state stopped. It is a second vehicle_state reader because a reader that
/// requests a deadline matches only writers that offer one (Cyclone DDS writers offer none by default): the data
/// reader stays without a deadline and matches every writer.

#include <cstdint>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "row/transport/backend.hpp"

namespace row::transport::fastdds {

/// @return the QoS of the writer of `topic`. `config.max_instances` and `config.liveliness_lease` must be positive
///         (make_backend checks). Does not read a clock; allocates nothing beyond the returned value.
eprosima::fastdds::dds::DataWriterQos writer_qos(Topic topic, const BackendConfig& config);

/// @return the QoS of the reader of `topic` (reader_qos_of: best effort, volatile, depth 1 for vehicle_state with
///         config.best_effort_state), compatible with writer_qos(topic, config) of a peer with the same liveliness
///         lease or a shorter one.
eprosima::fastdds::dds::DataReaderQos reader_qos(Topic topic, const BackendConfig& config);

/// @return the QoS of the vehicle_state watch reader: best effort, keep-last 1, deadline config.liveliness_lease.
///         It matches the writers of writer_qos(vehicle_state) with the same or a shorter lease; its samples are
///         never taken (KEEP_LAST 1 bounds its history).
eprosima::fastdds::dds::DataReaderQos watch_reader_qos(const BackendConfig& config);

/// The least keep-last depth per instance of a reliable volatile writer (see writer_qos()). Every topic of qos_of
/// is transient-local, so no writer takes it.
constexpr std::int32_t writer_repair_depth = 8;

/// @return the reliable writer's heartbeat period the backend uses, in milliseconds.
constexpr int heartbeat_period_ms = 20;

}  // namespace row::transport::fastdds
