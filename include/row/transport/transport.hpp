#pragma once
/// @file
/// @brief The Transport: what a vehicle uses to talk. A backend (any vendor) plus validation and counters.
///
/// @code
///   auto opened = row::transport::Transport::open("cyclonedds", config);
///   auto& t = *std::get<std::unique_ptr<row::transport::Transport>>(opened);
///   t.publish(row::VehicleState{...}, now);
///   std::vector<row::transport::Incoming> in;
///   t.drain(now, in);  // only valid messages and peer events arrive here
/// @endcode

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

#include "row/transport/backend.hpp"
#include "row/transport/inproc.hpp"
#include "row/transport/validation.hpp"

namespace row::transport {

struct TransportStats {
  std::array<std::uint64_t, topic_count> sent{};
  std::array<std::uint64_t, topic_count> received{};       ///< accepted by validation
  std::array<std::uint64_t, refusal_count> refused{};      ///< incoming samples refused, by reason
  std::uint64_t refused_outgoing = 0;                       ///< publish() calls refused by validation
  std::uint64_t peer_events = 0;
  std::uint64_t refused_total() const noexcept;
};

class Transport;
using TransportOrError = std::variant<std::unique_ptr<Transport>, Error>;

/// Not thread-safe: one vehicle's step owns it. (The backend beneath is thread-safe.)
class Transport {
 public:
  /// @param segment_length_m BackendConfig::segment_length_m of the backend (0: no road-segment partitions).
  Transport(std::unique_ptr<Backend> backend, std::shared_ptr<IncomingQueue> queue, ValidationLimits limits = {},
            double segment_length_m = 0.0);

  /// @brief Makes a backend by vendor name (see make_backend) and wraps it.
  /// @return the transport, or the factory's Error.
  static TransportOrError open(std::string_view vendor, const BackendConfig& config,
                               std::shared_ptr<InprocBus> bus = nullptr, ValidationLimits limits = {});

  /// @brief Validates `message` as a receiver at `now` would, then writes it. With road-segment partitions, a
  /// VehicleState (the vehicle's own: one vehicle per Transport) whose segment differs from the last one first moves
  /// the backend there (Backend::move_to_segment).
  /// @return ok; invalid_argument when validation refuses it (counted in refused_outgoing); the backend's status.
  Status publish(const Message& message, Time now);

  /// @brief Appends to `out` every valid message and peer event received since the last call, in arrival order.
  /// Refused samples are counted by reason and dropped; so is a sample whose sender (sender_of) is not the DDS
  /// partition it arrived in, when the backend uses partitions (Refusal::wrong_partition; a vehicle_state partition
  /// `s<k>.<id>` names the sender after its first '.'). Never blocks. Allocates.
  void drain(Time now, std::vector<Incoming>& out);

  /// Blocks until something was received or `timeout` passed (wall clock; for process loops).
  bool wait_for(std::chrono::nanoseconds timeout) { return queue_->wait_for(timeout); }

  const TransportStats& stats() const noexcept { return stats_; }
  /// The raw backend, for fault agents that must write what validation would refuse.
  Backend& backend() noexcept { return *backend_; }
  const char* vendor() const noexcept { return backend_->vendor(); }
  /// The road segment the vehicle's last published state was in; std::nullopt before the first, or segments off.
  std::optional<std::int32_t> segment() const noexcept { return segment_; }

 private:
  std::unique_ptr<Backend> backend_;
  std::shared_ptr<IncomingQueue> queue_;
  ValidationLimits limits_;
  TransportStats stats_;
  std::vector<Received> scratch_;
  double segment_length_m_ = 0.0;
  std::optional<std::int32_t> segment_;
};

}  // namespace row::transport
