#pragma once
/// @file
/// @brief The adapter's one piece of process-wide state: which Cyclone domains it has created, and for how many
/// backends.
///
/// Cyclone keeps one domain per id per process: dds_create_domain() fails with PRECONDITION_NOT_MET when the id
/// exists, and deleting a domain deletes every participant in it. Two backends in one process on one domain id (the
/// tests do this so that two participants hear each other) therefore share one domain: the first acquire_domain()
/// creates it with its configuration XML, later ones take a reference, and the last lease to go deletes it. The
/// registry lives as long as the process (it is never destroyed, so a backend destroyed during static destruction
/// still finds it).

#include <string>
#include <variant>

#include "row/transport/status.hpp"

namespace row::transport::cyclonedds {

/// @brief A counted reference to a Cyclone domain created by this adapter. Move-only; releasing the last lease of a
/// domain id deletes the domain (and whatever is still in it).
class DomainLease {
 public:
  DomainLease() noexcept = default;
  explicit DomainLease(int domain_id) noexcept : domain_id_{domain_id} {}
  DomainLease(DomainLease&& other) noexcept;
  DomainLease& operator=(DomainLease&& other) noexcept;
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;
  ~DomainLease();

  /// @return the leased domain id, or -1 for an empty lease.
  int domain_id() const noexcept { return domain_id_; }

 private:
  int domain_id_ = -1;
};

/// @brief Takes a reference to domain `domain_id`, creating it with configuration `xml` when this process has none.
/// @return the lease; or an Error: invalid_argument when the domain already exists in this process with a different
///         configuration (Cyclone cannot apply two), unavailable when it exists but was not created by this adapter
///         (its configuration is unknown and might not be loopback-only), or to_status() of dds_create_domain's code.
/// Allocates; thread-safe.
std::variant<DomainLease, Error> acquire_domain(int domain_id, const std::string& xml);

}  // namespace row::transport::cyclonedds
