#pragma once
/// @file
/// @brief Where the participant's QoS comes from: the compiled-in loopback profile or the user's XML file.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <variant>

#include "row/transport/backend.hpp"

namespace row::transport::fastdds {

/// The text of config/fastdds-loopback.xml, compiled in by row_embed_file().
extern const char* const default_profile_xml;

/// The participant profile the backend takes from the loaded XML, in the shipped file and in a user's file alike.
inline constexpr const char* participant_profile_name = "row_participant";

/// @brief Loads the participant profile: from `config.vendor_config_text` when set (the XML network_config.hpp
/// generates; loaded into the registry, so once per process), else from the compiled-in loopback configuration when
/// `config.vendor_config_file` is empty (loaded into Fast DDS's process-wide profile registry once), otherwise from
/// that file. Then sets the participant name to `config.participant_name` and gives a multicast initial peer
/// without a port the domain's discovery multicast port (Fast DDS 2.9.1 would give it the unicast ports of the
/// first participant ids, where nobody listens). With config.security, adds the DDS Security properties:
/// builtin.PKI-DH, builtin.Access-Permissions and builtin.AES-GCM-GMAC with the files as file: URIs.
///
/// @return the participant QoS, or an Error: invalid_argument when the user's file does not load or defines no
///         profile "row_participant", or when the domain's ports would pass 65535 (Fast DDS would exit());
///         vendor_error when the compiled-in profile does not load (a broken build).
/// Allocates; thread-safe (the registry is locked by Fast DDS; a concurrent first load may log a harmless
/// "Error adding profile" line).
std::variant<eprosima::fastdds::dds::DomainParticipantQos, Error> participant_qos(const BackendConfig& config);

}  // namespace row::transport::fastdds
