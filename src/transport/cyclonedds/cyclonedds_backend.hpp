#pragma once
/// @file
/// @brief The Cyclone DDS backend's factory: the only name of this folder that the rest of the project sees. No
/// Cyclone type appears here.

#include <memory>

#include "row/transport/backend.hpp"

namespace row::transport::cyclonedds {

/// @brief Makes a Cyclone DDS backend: one participant on domain config.domain_id, one topic and writer per Topic, a
/// reader with a listener for each topic of config.subscriptions (empty: every topic). What the readers receive is
/// converted (not validated) and pushed to `queue`, with PeerEvents for vehicle_state instances that come alive or
/// are lost (writer liveliness lease config.liveliness_lease, or disposal at a clean exit).
///
/// The domain is configured with, in this order: config.vendor_config_text (the XML generated for a --network spec
/// other than loopback, network_config.hpp) when not empty, else the XML text of config.vendor_config_file when
/// not empty, else config/cyclonedds-loopback.xml (embedded at build time: loopback only). Several backends of one
/// process may share a domain id: they share one Cyclone domain, which must then get the same XML (see
/// domain_registry.hpp). A backend does not hear itself. Destroying the backend deletes its participant; no listener
/// runs after the destructor returns.
///
/// @code
///   auto queue = std::make_shared<row::transport::IncomingQueue>();
///   row::transport::BackendConfig config;
///   config.domain_id = 42;
///   config.participant_name = "car1";
///   auto made = row::transport::cyclonedds::make_backend(config, queue);
/// @endcode
///
/// @return the backend; or an Error: invalid_argument (null queue, domain id outside 0..232, non-positive
///         max_instances or liveliness_lease, unreadable vendor config file, the domain exists in this process
///         with another XML), unavailable (no participant could be made, e.g. no free participant index or the
///         interface is missing; or the domain was created outside this adapter), vendor_error (any other Cyclone
///         failure; the message names the call). Allocates; thread-safe.
BackendOrError make_backend(const BackendConfig& config, std::shared_ptr<IncomingQueue> queue);

}  // namespace row::transport::cyclonedds
