#pragma once
/// @file
/// @brief The Fast DDS backend's factory: the only declaration of this folder the rest of the project sees.
///
/// No Fast DDS type appears here; the vendor headers are included by the adapter's .cpp files only.

#include <memory>

#include "row/transport/backend.hpp"

namespace row::transport::fastdds {

/// @brief Makes a Fast DDS backend: one participant on `config.domain_id`, one topic and one writer per Topic, and
/// a reader (with a listener pushing into `queue`) for each topic of `config.subscriptions` (empty: every topic).
///
/// The participant takes the profile "row_participant" of, in this order: `config.vendor_config_text` (the XML
/// generated for a --network spec other than loopback, network_config.hpp) when not empty, else
/// `config.vendor_config_file` when not empty, else the shipped loopback-only configuration
/// (config/fastdds-loopback.xml, compiled in). Received samples are converted, not validated, and pushed as
/// Message; the vehicle_state reader also pushes PeerEvent{id, true} before a peer's first state and
/// PeerEvent{id, false} when that state stops: its writer left (its backend closed) or lost its liveliness, its
/// instance was disposed, or no state of it came for one liveliness_lease (the watch reader's deadline, how a peer
/// that died or froze is found; topic_qos.hpp). The backend does not set the participant lease: it is Fast DDS's
/// default (20 s) unless the XML sets it. Samples written by this backend itself are not delivered to it. Several
/// backends of one process on one domain hear each other.
///
/// @code
///   auto queue = std::make_shared<row::transport::IncomingQueue>();
///   row::transport::BackendConfig config;
///   config.domain_id = 150;
///   config.participant_name = "car1";
///   auto made = row::transport::fastdds::make_backend(config, queue);
///   if (auto* error = std::get_if<row::transport::Error>(&made)) { /* report error->message */ }
/// @endcode
///
/// @param config what to create; see BackendConfig.
/// @param queue where the listeners push what they receive; must not be null.
/// @return the backend, or an Error:
///   - invalid_argument: null queue, domain id outside 0..232, max_instances or liveliness_lease not positive, a
///     subscription that is not a Topic, or a vendor_config_file that does not load or lacks "row_participant";
///   - unavailable: Fast DDS could not create the participant (for example no free port);
///   - vendor_error: Fast DDS refused a type, topic, writer or reader (the message says which).
/// Allocates; thread-safe (the vendor's profile registry is process-wide, see docs/transport-fastdds.md).
BackendOrError make_backend(const BackendConfig& config, std::shared_ptr<IncomingQueue> queue);

}  // namespace row::transport::fastdds
