#pragma once
/// @file
/// @brief The project's per-topic QoS (row::transport::qos_of) expressed in Fast DDS writer and reader QoS.
///
/// Beyond qos_of(): explicit ResourceLimits (max_instances from the config, depth samples per instance: Fast DDS's
/// default caps a keyed topic at 10 instances), a 20 ms reliable heartbeat (the default 3 s would stall repairs
/// past the protocol's 3 s feedback window), data sharing off (no /dev/shm segments), history memory that may grow
/// (strings are unbounded in the IDL), XCDR1 representation (the types are @final; Cyclone DDS expects XCDR1), and
/// on the vehicle_state writer AUTOMATIC liveliness with lease config.liveliness_lease (what Cyclone DDS readers
/// watch).
///
/// The readers request no liveliness lease (infinite, which matches a writer of any lease). Fast DDS 2.9.1 tracks
/// writer liveliness with the reader's lease, but asserts every tracked AUTOMATIC writer whenever any one is heard
/// from (fixed upstream in 2.14.1, eProsima/Fast-DDS pull request 4501): it never reports a killed peer while another writer,
/// the backend's own included, publishes. Tracking it would only cost timers. The backend detects lost peers with
/// the participant lease instead (participant_setup.hpp).

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "row/transport/backend.hpp"

namespace row::transport::fastdds {

/// @return the QoS of the writer of `topic`. `config.max_instances` and `config.liveliness_lease` must be positive
///         (make_backend checks). Does not read a clock; allocates nothing beyond the returned value.
eprosima::fastdds::dds::DataWriterQos writer_qos(Topic topic, const BackendConfig& config);

/// @return the QoS of the reader of `topic`, compatible with writer_qos(topic, config) of a peer with the same
///         liveliness lease or a shorter one.
eprosima::fastdds::dds::DataReaderQos reader_qos(Topic topic, const BackendConfig& config);

/// @return the reliable writer's heartbeat period the backend uses, in milliseconds (documented, tested).
constexpr int heartbeat_period_ms = 20;

}  // namespace row::transport::fastdds
