#pragma once
/// @file
/// @brief Makes a backend by vendor name, in the manner of Vanetza's create_link_layer.
///
/// @code
///   auto queue = std::make_shared<row::transport::IncomingQueue>();
///   row::transport::BackendConfig config;
///   config.domain_id = 42;
///   config.participant_name = "car1";
///   auto made = row::transport::make_backend("cyclonedds", config, queue);
///   if (auto* error = std::get_if<row::transport::Error>(&made)) { /* report error->message */ }
/// @endcode

#include <memory>
#include <string_view>
#include <variant>
#include <vector>

#include "row/transport/backend.hpp"
#include "row/transport/inproc.hpp"

namespace row::transport {

/// @brief Creates the named backend; its listeners push into `queue`.
/// @param vendor "inproc", "cyclonedds" or "fastdds".
/// @param bus for "inproc" only: the in-process bus the backend joins (ignored otherwise, may be null then).
/// @return the backend, or an Error: invalid_argument (unknown vendor, bad config), not_supported (vendor not built
///         in), unavailable / vendor_error (the vendor failed to create its entities; the message says why).
/// Allocates; thread-safe.
BackendOrError make_backend(std::string_view vendor, const BackendConfig& config, std::shared_ptr<IncomingQueue> queue,
                            std::shared_ptr<InprocBus> bus = nullptr);

/// @return the vendors built into this binary, e.g. {"inproc", "cyclonedds", "fastdds"}.
std::vector<std::string_view> available_vendors();

}  // namespace row::transport
