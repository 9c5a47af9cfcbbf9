#include "row/transport/config_checks.hpp"

#include <string>

namespace row::transport {

std::optional<Error> check_config(const BackendConfig& config, std::string_view vendor) {
  const std::string who = std::string(vendor) + ": ";
  if (config.domain_id < 0 || config.domain_id > max_domain_id) {
    return Error{Status::invalid_argument, who + "domain_id " + std::to_string(config.domain_id) + " is outside 0.." +
                                               std::to_string(max_domain_id)};
  }
  if (config.max_instances <= 0 || config.max_instances > max_instances_limit) {
    return Error{Status::invalid_argument, who + "max_instances must be in 1.." + std::to_string(max_instances_limit)};
  }
  if (config.liveliness_lease.count() <= 0) {
    return Error{Status::invalid_argument, who + "liveliness_lease must be positive"};
  }
  for (const Topic t : config.subscriptions) {
    if (static_cast<std::size_t>(t) >= topic_count) {
      return Error{Status::invalid_argument, who + "a subscription names no topic"};
    }
  }
  return std::nullopt;
}

}  // namespace row::transport
