#include "cyclonedds/domain_registry.hpp"

#include <dds/dds.h>

#include <map>
#include <mutex>
#include <utility>

#include "cyclonedds/status_mapping.hpp"

namespace row::transport::cyclonedds {
namespace {

struct DomainEntry {
  dds_entity_t handle = 0;
  std::string xml;
  int leases = 0;
};

struct Registry {
  std::mutex mutex;
  std::map<int, DomainEntry> domains;
};

/// @return the process's registry. Deliberately never destroyed (see the header).
Registry& registry() {
  static Registry* const instance = new Registry;
  return *instance;
}

/// @brief Drops one lease of `domain_id`; deletes the domain with the last one.
void release_domain(int domain_id) noexcept {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock{r.mutex};
  const auto it = r.domains.find(domain_id);
  if (it == r.domains.end()) {
    return;
  }
  if (--it->second.leases == 0) {
    dds_delete(it->second.handle);
    r.domains.erase(it);
  }
}

}  // namespace

DomainLease::DomainLease(DomainLease&& other) noexcept : domain_id_{std::exchange(other.domain_id_, -1)} {}

DomainLease& DomainLease::operator=(DomainLease&& other) noexcept {
  if (this != &other) {
    if (domain_id_ >= 0) {
      release_domain(domain_id_);
    }
    domain_id_ = std::exchange(other.domain_id_, -1);
  }
  return *this;
}

DomainLease::~DomainLease() {
  if (domain_id_ >= 0) {
    release_domain(domain_id_);
  }
}

std::variant<DomainLease, Error> acquire_domain(int domain_id, const std::string& xml) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock{r.mutex};
  const auto it = r.domains.find(domain_id);
  if (it != r.domains.end()) {
    if (it->second.xml != xml) {
      return Error{Status::invalid_argument, "cyclonedds: domain " + std::to_string(domain_id) +
                                                 " already exists in this process with a different configuration"};
    }
    ++it->second.leases;
    return DomainLease{domain_id};
  }
  const dds_entity_t handle = dds_create_domain(static_cast<dds_domainid_t>(domain_id), xml.c_str());
  if (handle == DDS_RETCODE_PRECONDITION_NOT_MET) {
    return Error{Status::unavailable, "cyclonedds: domain " + std::to_string(domain_id) +
                                          " was created in this process outside the cyclonedds backend; its "
                                          "configuration is unknown"};
  }
  if (handle < 0) {
    return to_error(handle, "cyclonedds: dds_create_domain(" + std::to_string(domain_id) + ")");
  }
  r.domains.emplace(domain_id, DomainEntry{handle, xml, 1});
  return DomainLease{domain_id};
}

}  // namespace row::transport::cyclonedds
