#include "participant_setup.hpp"

#include <cstring>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <string>

#include "duration.hpp"

namespace row::transport::fastdds {
namespace dds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

/// @return true when the registry holds the profile; fills `qos` then.
bool find_profile(dds::DomainParticipantFactory& factory, dds::DomainParticipantQos& qos) {
  return factory.get_participant_qos_from_profile(participant_profile_name, qos) == ReturnCode::RETCODE_OK;
}

}  // namespace

std::variant<dds::DomainParticipantQos, Error> participant_qos(const BackendConfig& config) {
  dds::DomainParticipantFactory* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (config.vendor_config_file.empty()) {
    if (!find_profile(*factory, qos)) {
      // Loading twice would add the profile twice (an error logged by Fast DDS): load only when it is missing.
      // A concurrent backend may win the race; then the second look-up below still finds the profile.
      (void)factory->load_XML_profiles_string(default_profile_xml, std::strlen(default_profile_xml));
      if (!find_profile(*factory, qos)) {
        return Error{Status::vendor_error,
                     "fastdds: the compiled-in profile 'row_participant' (config/fastdds-loopback.xml) did not load"};
      }
    }
  } else {
    if (factory->load_XML_profiles_file(config.vendor_config_file) != ReturnCode::RETCODE_OK) {
      return Error{Status::invalid_argument,
                   "fastdds: vendor_config_file '" + config.vendor_config_file + "' could not be loaded"};
    }
    if (!find_profile(*factory, qos)) {
      return Error{Status::invalid_argument, "fastdds: vendor_config_file '" + config.vendor_config_file +
                                                 "' defines no participant profile 'row_participant'"};
    }
  }
  qos.name(config.participant_name.empty() ? std::string{"row"} : config.participant_name);
  // Peer loss rests on the participant lease (see the header): it follows liveliness_lease, whatever the XML says.
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.leaseDuration = to_duration(config.liveliness_lease);
  discovery.leaseDuration_announcementperiod = to_duration(config.liveliness_lease / announcements_per_lease);
  return qos;
}

}  // namespace row::transport::fastdds
