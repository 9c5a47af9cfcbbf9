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
#include <utility>
#include <variant>
#include <vector>

#include "row/protocol/validation.hpp"
#include "row/transport/backend.hpp"
#include "row/transport/inproc.hpp"

namespace row::transport {

struct TransportStats {
  std::array<std::uint64_t, topic_count> sent{};
  std::array<std::uint64_t, topic_count> received{};   ///< accepted by validation
  std::array<std::uint64_t, refusal_count> refused{};  ///< incoming samples refused, by reason
  std::uint64_t refused_outgoing = 0;                  ///< publish() calls refused by validation
  std::uint64_t peer_events = 0;
  std::uint64_t refused_total() const noexcept;
};

/// @return a wake filter (Transport::set_wake_filter) that passes only the negotiation messages addressed to `self`:
/// a MergeRequest or a MergeResponse whose `to` is `self`. Unvalidated items are judged as they come (validation
/// still runs in drain); a forged one costs at most a wake-up.
IncomingQueue::WakeFilter wake_on_negotiation_for(VehicleId self);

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

  /// Blocks until something that wakes (set_wake_filter; by default anything) was received or `timeout` passed
  /// (wall clock; for process loops). @return true when something is queued.
  bool wait_for(std::chrono::nanoseconds timeout) { return queue_->wait_for(timeout); }

  /// @brief Which arrivals end wait_for early (IncomingQueue::set_wake_filter): by default every one, which a
  /// lockstep vehicle needs (it counts the step's samples as they come). A vehicle that drains at its own step
  /// anyway wakes only for what it must answer at once (wake_on_negotiation_for), or for nothing (a filter that
  /// returns false): the rest is drained at its next step, and no thread is woken per state sample. Drain is
  /// unchanged: it returns everything received, waking or not.
  void set_wake_filter(IncomingQueue::WakeFilter filter) { queue_->set_wake_filter(std::move(filter)); }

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
