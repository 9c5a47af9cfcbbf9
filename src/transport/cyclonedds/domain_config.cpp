#include "cyclonedds/domain_config.hpp"

#include <utility>

#include "row/io/input_file.hpp"

namespace row::transport::cyclonedds {

std::variant<std::string, Error> domain_config_xml(const BackendConfig& config) {
  if (!config.vendor_config_text.empty()) return config.vendor_config_text;  // generated: network_config.hpp
  if (config.vendor_config_file.empty()) {
    return std::string{default_config_xml};
  }
  auto text = io::read_input(config.vendor_config_file, io::max_vendor_xml_bytes);
  if (auto* e = std::get_if<io::InputError>(&text)) {
    return Error{Status::invalid_argument,
                 "cyclonedds: cannot read the vendor config file '" + config.vendor_config_file + "': " + e->reason};
  }
  std::string xml = std::get<std::string>(std::move(text));
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos) {
    return Error{Status::invalid_argument,
                 "cyclonedds: vendor config file '" + config.vendor_config_file + "' is empty"};
  }
  return xml;
}

}  // namespace row::transport::cyclonedds
