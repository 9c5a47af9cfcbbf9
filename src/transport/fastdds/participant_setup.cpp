#include "participant_setup.hpp"

#include <fastrtps/utils/IPLocator.h>
#include <unistd.h>

#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <mutex>
#include <optional>
#include <string>
#include <variant>

#include "row/io/input_file.hpp"

namespace row::transport::fastdds {
namespace dds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

/// @return true when the registry holds the profile; fills `qos` then.
bool find_profile(dds::DomainParticipantFactory& factory, dds::DomainParticipantQos& qos) {
  return factory.get_participant_qos_from_profile(participant_profile_name, qos) == ReturnCode::RETCODE_OK;
}

/// @return the profile "row_participant" from the compiled-in text or the user's file, or why it is missing.
std::variant<dds::DomainParticipantQos, Error> load_profile(const BackendConfig& config) {
  dds::DomainParticipantFactory* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (!config.vendor_config_text.empty()) {  // generated from --network (network_config.hpp)
    // The registry is process-wide and refuses a second "row_participant": load a text once, and only one.
    static std::mutex mutex;
    static std::optional<std::string> loaded;
    const std::lock_guard<std::mutex> lock(mutex);
    const auto& text = config.vendor_config_text;
    if (!loaded && factory->load_XML_profiles_string(text.c_str(), text.size()) == ReturnCode::RETCODE_OK) {
      loaded = text;
    }
    if (loaded == text && find_profile(*factory, qos)) return qos;
    return Error{Status::invalid_argument,
                 "fastdds: the network profile did not load: a process takes one network configuration, and none "
                 "after a participant with the loopback default"};
  }
  if (config.vendor_config_file.empty()) {
    if (find_profile(*factory, qos)) return qos;
    // Loading twice would add the profile twice (an error logged by Fast DDS): load only when it is missing.
    // A concurrent backend may win the race; then the second look-up below still finds the profile.
    (void)factory->load_XML_profiles_string(default_profile_xml, std::strlen(default_profile_xml));
    if (find_profile(*factory, qos)) return qos;
    return Error{Status::vendor_error,
                 "fastdds: the compiled-in profile 'row_participant' (config/fastdds-loopback.xml) did not load"};
  }
  // Fast DDS opens the file itself: refuse a FIFO, a device or a huge file before it does (it would block or read on).
  auto checked = io::open_input(config.vendor_config_file, io::max_vendor_xml_bytes);
  if (auto* e = std::get_if<io::InputError>(&checked)) {
    return Error{Status::invalid_argument,
                 "fastdds: cannot read vendor_config_file '" + config.vendor_config_file + "': " + e->reason};
  }
  if (factory->load_XML_profiles_file(config.vendor_config_file) != ReturnCode::RETCODE_OK) {
    return Error{Status::invalid_argument,
                 "fastdds: vendor_config_file '" + config.vendor_config_file + "' could not be loaded"};
  }
  if (find_profile(*factory, qos)) return qos;
  return Error{Status::invalid_argument, "fastdds: vendor_config_file '" + config.vendor_config_file +
                                             "' defines no participant profile 'row_participant'"};
}

/// @brief Turns on the builtin DDS Security plugins with the given files (paths the factory made absolute).
void set_security(dds::DomainParticipantQos& qos, const SecurityFiles& files) {
  auto& p = qos.properties().properties();
  // Fast DDS 2.9 wants "file://" and the path after it (so "file:///abs/path"); the factory made paths absolute.
  auto file = [](const std::string& path) { return "file://" + path; };
  p.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file(files.identity_ca));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", file(files.identity_certificate));
  p.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file(files.private_key));
  p.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", file(files.permissions_ca));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", file(files.governance));
  p.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", file(files.permissions));
  p.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

/// @return the domain's SPDP multicast port, or nothing when the ports of this domain (multicast, and unicast of
///         the first participant) pass 65535: Fast DDS would then end the process with exit().
std::optional<std::uint32_t> multicast_port(const eprosima::fastrtps::rtps::PortParameters& p, int domain_id) {
  const std::uint64_t domain_base =
      std::uint64_t{p.portBase} + std::uint64_t{p.domainIDGain} * static_cast<std::uint64_t>(domain_id);
  const std::uint64_t highest = domain_base + std::max({p.offsetd0, p.offsetd1, p.offsetd2, p.offsetd3});
  if (highest > 65535) return std::nullopt;
  return static_cast<std::uint32_t>(domain_base + p.offsetd0);
}

/// @brief Turns Fast DDS's intraprocess delivery off, process-wide, after any profile (which may set it) loaded:
/// participants of one process then talk over UDP on 127.0.0.1 as participants of two processes do. With it on
/// (the vendor's default), a reliable reader in one participant of a process sometimes never received a
/// transient-local writer's samples from another participant of the same process, on a loaded host (the vendor's
/// race; docs/testing.md, sixth hunt).
void intraprocess_off() {
  namespace xml = eprosima::fastrtps::xmlparser;
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  auto settings = xml::XMLProfileManager::library_settings();
  if (settings.intraprocess_delivery == eprosima::fastrtps::INTRAPROCESS_OFF) return;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  xml::XMLProfileManager::library_settings(settings);
}

}  // namespace

std::variant<dds::DomainParticipantQos, Error> participant_qos(const BackendConfig& config) {
  auto loaded = load_profile(config);
  if (std::holds_alternative<Error>(loaded)) return loaded;
  intraprocess_off();
  auto& qos = std::get<dds::DomainParticipantQos>(loaded);
  qos.name(config.participant_name.empty() ? std::string{"row"} : config.participant_name);

  auto& wire = qos.wire_protocol();
  const auto port = multicast_port(wire.port, config.domain_id);
  if (!port) {
    return Error{Status::invalid_argument,
                 "fastdds: the RTPS ports of domain " + std::to_string(config.domain_id) + " pass 65535"};
  }
  // Fast DDS 2.9.1 gives an initial peer without a port the unicast ports of participants 0..maxInitialPeersRange,
  // a multicast one included, so an SPDP multicast peer would go to ports nobody listens on: give it its port.
  for (auto& peer : wire.builtin.initialPeersList) {
    if (peer.port == 0 && eprosima::fastrtps::rtps::IPLocator::isMulticast(peer)) peer.port = *port;
  }
  if (config.security.enabled()) set_security(qos, config.security);
  return loaded;
}

}  // namespace row::transport::fastdds
