#include "cyclonedds/topic_qos.hpp"

#include <chrono>

namespace row::transport::cyclonedds {
namespace {

/// How long a reliable write may block on a full writer history before it fails with a timeout.
constexpr dds_duration_t reliable_max_blocking = DDS_MSECS(100);

/// @brief Sets the policies that topic, writer and reader share.
void set_common(dds_qos_t* qos, Topic t, const BackendConfig& config) noexcept {
  const TopicQos q = qos_of(t);
  if (q.reliable) {
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, reliable_max_blocking);
  } else {
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  dds_qset_durability(qos, q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, q.depth);
  dds_qset_resource_limits(qos, DDS_LENGTH_UNLIMITED, config.max_instances, q.depth);
}

/// @return a new QoS object with the shared policies of topic `t` set, or null.
QosPtr make_common(Topic t, const BackendConfig& config) {
  QosPtr qos{dds_create_qos()};
  if (qos) {
    set_common(qos.get(), t, config);
  }
  return qos;
}

}  // namespace

QosPtr make_topic_qos(Topic t, const BackendConfig& config) { return make_common(t, config); }

QosPtr make_writer_qos(Topic t, const BackendConfig& config) {
  QosPtr qos = make_common(t, config);
  if (!qos) {
    return qos;
  }
  dds_qset_ignorelocal(qos.get(), DDS_IGNORELOCAL_PARTICIPANT);
  if (t == Topic::vehicle_state) {
    const auto lease = std::chrono::duration_cast<std::chrono::nanoseconds>(config.liveliness_lease);
    dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, static_cast<dds_duration_t>(lease.count()));
  }
  return qos;
}

QosPtr make_reader_qos(Topic t, const BackendConfig& config) {
  QosPtr qos = make_common(t, config);
  if (qos) {
    dds_qset_ignorelocal(qos.get(), DDS_IGNORELOCAL_PARTICIPANT);
  }
  return qos;
}

QosPtr make_participant_qos(const BackendConfig& config) {
  QosPtr qos{dds_create_qos()};
  if (qos && !config.participant_name.empty()) {
    dds_qset_userdata(qos.get(), config.participant_name.data(), config.participant_name.size());
  }
  return qos;
}

}  // namespace row::transport::cyclonedds
