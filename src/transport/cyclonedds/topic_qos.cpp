#include "cyclonedds/topic_qos.hpp"

#include <array>
#include <chrono>
#include <string>

#include "row/transport/segments.hpp"

namespace row::transport::cyclonedds {
namespace {

/// @brief Sets a "file:" URI property (a path the factory made absolute).
void set_file_prop(dds_qos_t* qos, const char* name, const std::string& path) {
  dds_qset_prop(qos, name, ("file:" + path).c_str());
}

/// @brief Sets the DDS Security properties of a participant: Cyclone's builtin plugins (libdds_security_auth, _ac,
/// _crypto; Debian's build looks them up in /usr/lib/<arch>/libddsc0debian/) and the files.
void set_security(dds_qos_t* qos, const SecurityFiles& files) {
  dds_qset_prop(qos, "dds.sec.auth.library.path", "dds_security_auth");
  dds_qset_prop(qos, "dds.sec.auth.library.init", "init_authentication");
  dds_qset_prop(qos, "dds.sec.auth.library.finalize", "finalize_authentication");
  dds_qset_prop(qos, "dds.sec.access.library.path", "dds_security_ac");
  dds_qset_prop(qos, "dds.sec.access.library.init", "init_access_control");
  dds_qset_prop(qos, "dds.sec.access.library.finalize", "finalize_access_control");
  dds_qset_prop(qos, "dds.sec.crypto.library.path", "dds_security_crypto");
  dds_qset_prop(qos, "dds.sec.crypto.library.init", "init_crypto");
  dds_qset_prop(qos, "dds.sec.crypto.library.finalize", "finalize_crypto");
  set_file_prop(qos, "dds.sec.auth.identity_ca", files.identity_ca);
  set_file_prop(qos, "dds.sec.auth.identity_certificate", files.identity_certificate);
  set_file_prop(qos, "dds.sec.auth.private_key", files.private_key);
  set_file_prop(qos, "dds.sec.access.permissions_ca", files.permissions_ca);
  set_file_prop(qos, "dds.sec.access.governance", files.governance);
  set_file_prop(qos, "dds.sec.access.permissions", files.permissions);
}

/// How long a reliable write may block on a full writer history before it fails with a timeout.
constexpr dds_duration_t reliable_max_blocking = DDS_MSECS(100);

/// @brief Sets the policies that topic, writer and reader share, from `q` (qos_of or reader_qos_of).
void set_common(dds_qos_t* qos, const TopicQos& q, const BackendConfig& config) noexcept {
  if (q.reliable) {
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, reliable_max_blocking);
  } else {
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  dds_qset_durability(qos, q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, q.depth);
  dds_qset_resource_limits(qos, DDS_LENGTH_UNLIMITED, config.max_instances, q.depth);
}

/// @return a new QoS object with the shared policies `q` set, or null.
QosPtr make_common(const TopicQos& q, const BackendConfig& config) {
  QosPtr qos{dds_create_qos()};
  if (qos) {
    set_common(qos.get(), q, config);
  }
  return qos;
}

}  // namespace

QosPtr make_topic_qos(Topic t, const BackendConfig& config) { return make_common(qos_of(t), config); }

QosPtr make_writer_qos(Topic t, const BackendConfig& config) {
  QosPtr qos = make_common(qos_of(t), config);
  if (!qos) {
    return qos;
  }
  dds_qset_ignorelocal(qos.get(), DDS_IGNORELOCAL_PARTICIPANT);
  if (!config.partition.empty()) {
    dds_qset_partition1(qos.get(), config.partition.c_str());
  }
  if (t == Topic::vehicle_state) {
    const auto lease = std::chrono::duration_cast<std::chrono::nanoseconds>(config.liveliness_lease);
    dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, static_cast<dds_duration_t>(lease.count()));
  }
  return qos;
}

QosPtr make_reader_qos(Topic t, const BackendConfig& config) {
  QosPtr qos = make_common(reader_qos_of(t, config), config);  // best effort for vehicle_state when asked
  if (qos) {
    dds_qset_ignorelocal(qos.get(), DDS_IGNORELOCAL_PARTICIPANT);
    if (!config.partition.empty()) {
      dds_qset_partition1(qos.get(), "*");  // every vehicle's partition; docs/security.md says why not a list
    }
  }
  return qos;
}

QosPtr make_segment_writer_qos(const BackendConfig& config, std::int32_t k) {
  QosPtr qos = make_writer_qos(Topic::vehicle_state, config);
  if (qos) {
    const std::string name = segment_writer_partition(k, config.partition);
    dds_qset_partition1(qos.get(), name.c_str());
    // No writer lease: Cyclone 0.10, when a writer with a lease is deleted (the one of the segment left), marks the
    // other writers of that participant not alive at their readers for a sample (a lost/alive pair at every
    // handover, seen in transport_segments.cyclonedds). A killed or frozen process is then lost when its
    // participant's lease (Cyclone's default, 10 s) expires. (A participant lease of liveliness_lease, 1 s, made
    // Cyclone crash in ddsi_delete_proxy_participant_by_guid with 100 vehicle processes on a loaded host.)
    dds_qset_liveliness(qos.get(), DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
  }
  return qos;
}

QosPtr make_segment_reader_qos(const BackendConfig& config, std::int32_t j) {
  QosPtr qos = make_reader_qos(Topic::vehicle_state, config);
  if (qos) {
    const std::array<std::string, 2> names = segment_reader_partitions(j);
    std::array<const char*, 2> ps{names[0].c_str(), names[1].c_str()};
    dds_qset_partition(qos.get(), static_cast<uint32_t>(ps.size()), ps.data());
  }
  return qos;
}

QosPtr make_participant_qos(const BackendConfig& config) {
  QosPtr qos{dds_create_qos()};
  if (qos && !config.participant_name.empty()) {
    dds_qset_userdata(qos.get(), config.participant_name.data(), config.participant_name.size());
  }
  if (qos && config.security.enabled()) {
    set_security(qos.get(), config.security);
  }
  return qos;
}

}  // namespace row::transport::cyclonedds
