#pragma once
/// @file
/// @brief The raw ping-pong of `row bench latency`: one vendor's plain participants, without the project's layers.
///
/// Both ends write and read the project's own wire types (idl/row/messages.idl: a MergeRequest out, a MergeResponse
/// back, with the same field values as the negotiation, so the payloads have the same size) on topics of their own
/// ("row_bench_ping", "row_bench_pong"), with the QoS of the negotiation topics (qos_of(Topic::merge_request):
/// reliable, transient-local, keep-last 16) and the shipped loopback-only vendor configuration. What they leave out
/// is everything of the project's: no Transport, no validation, no queue between the vendor's thread and the
/// vehicle's, no protocol objects. The echo stamps its reply with CLOCK_MONOTONIC, so that a round trip splits into
/// its two legs. The echo answers from the vendor's data-available callback; the pinger blocks on
/// a condition variable that its callback signals, as a plain application waiting for a reply would.
///
/// @code
///   std::string error;
///   auto pinger = row::bench::make_raw_pinger("cyclonedds", 171, error);
///   if (pinger && pinger->ping(1, std::chrono::seconds{1})) { /* answered */ }
/// @endcode

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace row::bench {

/// The ids and values both ends write: the same as the negotiation's request and response (latency.cpp).
inline constexpr const char* raw_requester_id = "ego";
inline constexpr const char* raw_responder_id = "f2";

/// The pinging end. Not thread-safe: one caller.
class RawPinger {
 public:
  virtual ~RawPinger() = default;
  /// @brief Writes request `id` and blocks until the echo of `id` is read or `timeout` has passed.
  /// @return when answered in time, the instant (CLOCK_MONOTONIC, ns) the echo wrote its reply; nullopt otherwise.
  virtual std::optional<std::int64_t> ping(std::uint64_t id, std::chrono::nanoseconds timeout) = 0;
};

/// The echoing end: answers every request on the vendor's listener thread until destroyed.
class RawEcho {
 public:
  virtual ~RawEcho() = default;
};

/// @brief Makes the pinging end on `domain` with `vendor` ("cyclonedds" or "fastdds").
/// @return the pinger, or null with `error` saying why (vendor not built in, entity creation failed).
std::unique_ptr<RawPinger> make_raw_pinger(std::string_view vendor, int domain, std::string& error);

/// @brief Makes the echoing end on `domain` with `vendor`. @return the echo, or null with `error` saying why.
std::unique_ptr<RawEcho> make_raw_echo(std::string_view vendor, int domain, std::string& error);

}  // namespace row::bench
