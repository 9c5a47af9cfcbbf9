#pragma once
/// @file
/// @brief Result codes of the transport layer. Every adapter converts its vendor's return codes to these in one
/// place (its `to_status` function); no vendor code escapes an adapter.

#include <cstdint>
#include <string>

namespace row::transport {

enum class Status : std::uint8_t {
  ok = 0,
  invalid_argument,  ///< The caller passed something the transport refuses (an invalid message, a bad config).
  not_supported,     ///< The vendor was not built in, or the topic is not subscribed/published.
  unavailable,       ///< The vendor could not create an entity (no interface, no free participant index, ...).
  timeout,           ///< A bounded wait ended without the awaited event.
  vendor_error,      ///< Any other failure reported by the vendor library.
};

/// @return a short lower-case name, e.g. "invalid_argument".
const char* to_string(Status s) noexcept;

/// A status with a human-readable explanation, for factory functions that can fail in many ways.
struct Error {
  Status status = Status::ok;
  std::string message;
};

}  // namespace row::transport
