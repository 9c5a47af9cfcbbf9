#include "cyclonedds/domain_config.hpp"

#include <fstream>
#include <sstream>

namespace row::transport::cyclonedds {

std::variant<std::string, Error> domain_config_xml(const BackendConfig& config) {
  if (!config.vendor_config_text.empty()) return config.vendor_config_text;  // generated: network_config.hpp
  if (config.vendor_config_file.empty()) {
    return std::string{default_config_xml};
  }
  std::ifstream in{config.vendor_config_file, std::ios::binary};
  if (!in) {
    return Error{Status::invalid_argument, "cyclonedds: cannot open vendor config file '" +
                                               config.vendor_config_file + "'"};
  }
  if (in.peek() == std::ifstream::traits_type::eof()) {
    return Error{Status::invalid_argument,
                 "cyclonedds: vendor config file '" + config.vendor_config_file + "' is empty or unreadable"};
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad() || text.fail()) {
    return Error{Status::invalid_argument, "cyclonedds: cannot read vendor config file '" +
                                               config.vendor_config_file + "'"};
  }
  std::string xml = text.str();
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos) {
    return Error{Status::invalid_argument,
                 "cyclonedds: vendor config file '" + config.vendor_config_file + "' is empty"};
  }
  return xml;
}

}  // namespace row::transport::cyclonedds
