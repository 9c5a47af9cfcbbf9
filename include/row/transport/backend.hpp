#pragma once
/// @file
/// @brief The seam between the project and a DDS vendor: the interface every adapter implements.
///
/// A backend writes the project's own message values and hands what it receives, still unvalidated, to an
/// IncomingQueue that the vehicle drains at its own step. No vendor type appears here. Backends are made by
/// make_backend() (backend_factory.hpp), by name: "inproc", "cyclonedds", "fastdds".
///
/// Threading: write() may be called from any thread; the vendor's listener threads push into the queue.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "row/protocol/messages.hpp"
#include "row/transport/status.hpp"

namespace row::transport {

/// A peer's state stream came alive or was lost (DDS liveliness / instance state of its vehicle_state instance).
struct PeerEvent {
  VehicleId peer;
  bool alive = false;
};

/// What a backend hands up: a decoded sample (not yet validated) or a peer event.
using Incoming = std::variant<Message, PeerEvent>;

/// An item as a backend received it, with the DDS partition its writer published in.
struct Received {
  Incoming item;
  /// std::nullopt: the backend does not publish in partitions (BackendConfig::partition empty), nothing to check.
  /// Otherwise the writer's one partition name, or "" when it offered none or several (never a vehicle id).
  std::optional<std::string> partition;
};

/// The queue between the vendor's listener threads and the vehicle's step. Thread-safe.
class IncomingQueue {
 public:
  /// Appends one item and wakes a waiting reader. Allocates.
  void push(Incoming item);
  /// Appends one item received from a writer of `partition` (see Received::partition). Allocates.
  void push(Incoming item, std::optional<std::string> partition);
  /// Moves every queued item to the end of `out`, in arrival order. Never blocks on an empty queue.
  void take(std::vector<Incoming>& out);
  /// The same, with each item's partition.
  void take(std::vector<Received>& out);
  /// Blocks until an item that wakes (set_wake_filter; by default every item) was pushed since the last take, or
  /// `timeout` has passed (wall clock, for process loops only).
  /// @return true when something is queued (waking or not).
  bool wait_for(std::chrono::nanoseconds timeout);
  /// Wakes every waiter (used at shutdown).
  void interrupt();

  /// Says of a pushed item whether it ends a wait_for; called on the pushing (vendor) thread under the queue's lock,
  /// so it must be cheap, must not block and must not throw.
  using WakeFilter = std::function<bool(const Incoming&)>;
  /// @brief From now on only the items `filter` passes wake a waiter; the others are queued as before and taken by
  /// the next take(), but wake nobody (a vehicle that drains at its own step anyway is not woken once per sample).
  /// An empty filter (the default): every item wakes. Thread-safe. Allocates (the copy of the filter).
  void set_wake_filter(WakeFilter filter);

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Received> items_;
  WakeFilter wake_filter_;
  std::size_t waking_ = 0;  // items queued since the last take that the filter passed
  bool interrupted_ = false;
};

/// Which QoS a topic gets; docs/transport.md explains each choice.
struct TopicQos {
  bool reliable = true;
  bool transient_local = false;
  std::int32_t depth = 1;  ///< keep-last depth per instance
};

/// @return the project's QoS of a topic's writers (and, unless BackendConfig::best_effort_state, of its readers):
///         reliable, transient-local, keep-last 4 or 16 (docs/transport.md, "Topics", gives each choice).
TopicQos qos_of(Topic t) noexcept;

/// DDS Security with the OMG builtin plugins: authentication (builtin.PKI-DH), access control
/// (builtin.Access-Permissions) and encryption (builtin.AES-GCM-GMAC). Paths of the files `row security init`
/// writes (docs/security.md). All empty: security off; otherwise every one must be set.
struct SecurityFiles {
  std::string identity_ca;           ///< the identity CA's certificate (PEM)
  std::string identity_certificate;  ///< this participant's certificate, signed by identity_ca (PEM)
  std::string private_key;           ///< its private key (PEM, not encrypted)
  std::string permissions_ca;        ///< the CA that signed the governance and the permissions (PEM)
  std::string governance;            ///< the domain's governance document, signed (S/MIME)
  std::string permissions;           ///< this participant's permissions, signed (S/MIME)
  /// @return true when any file is named (the backend then checks that all are).
  bool enabled() const noexcept {
    return !identity_ca.empty() || !identity_certificate.empty() || !private_key.empty() || !permissions_ca.empty() ||
           !governance.empty() || !permissions.empty();
  }
};

struct BackendConfig {
  int domain_id = 0;               ///< DDS domain; tests use one of their own each.
  std::string participant_name;    ///< Usually the vehicle id; shown in vendor diagnostics.
  std::string vendor_config_file;  ///< A vendor XML file; empty: the shipped loopback-only default.
  /// A vendor XML document itself (network_config.hpp writes it from `--network`); when set it is used instead
  /// of vendor_config_file and of the shipped default.
  std::string vendor_config_text;
  std::vector<Topic> subscriptions;  ///< Topics to read; empty: every topic.
  /// Writer liveliness lease on the vehicle_state topic: a peer whose process dies or freezes is reported lost
  /// (PeerEvent{alive=false}) within about this time.
  std::chrono::milliseconds liveliness_lease{1000};
  std::int32_t max_instances = 512;  ///< Resource limit per keyed topic (vehicles). Fast DDS defaults to 10.
  /// The DDS partition every writer of this backend publishes in; empty: the default partition (and no check).
  /// When set (a vehicle's own id), readers subscribe with the partition "*" and each received sample carries its
  /// writer's partition (Received::partition), so that Transport::drain refuses a sample whose sender is not that
  /// partition (Refusal::wrong_partition). With security on, the permissions let a vehicle publish only there.
  std::string partition;
  /// Road-segment partitions of the vehicle_state topic (segments.hpp, docs/transport.md); 0: off (the default).
  /// When positive, the vehicle_state topic only is published in the partition `s<k>.<partition>` (`s<k>` when
  /// partition is empty) where k = floor(position_m / segment_length_m) of the vehicle's own last published state,
  /// and read from segments k-1, k, k+1 only; the backend has no vehicle_state writer until the first
  /// move_to_segment. A peer that leaves every segment read is reported lost (out of range).
  double segment_length_m = 0.0;
  /// Real-time vehicles: read the vehicle_state topic best-effort (volatile, keep-last 1; reader_qos_of). The
  /// writers stay reliable and transient-local, so this reader still matches every writer and the reliable readers
  /// of others (lockstep vehicles, the fleet's referee and recorder) are served as before; only this backend's
  /// readers neither acknowledge nor ask for repairs: a lost state is superseded by the next one 50 ms later.
  /// false (the default): reliable, as every other topic; lockstep fleets need it (every state of a step counts).
  bool best_effort_state = false;
  SecurityFiles security;  ///< DDS Security; all empty: off.
};

/// @return the QoS of the readers of topic `t` under `config`: qos_of(t), except vehicle_state when
///         config.best_effort_state: best effort, volatile (a best-effort reader gets no history), keep-last 1 (the
///         newest state is the one that matters). Thread-safe, allocates nothing.
TopicQos reader_qos_of(Topic t, const BackendConfig& config) noexcept;

class Backend {
 public:
  virtual ~Backend() = default;
  Backend() = default;
  Backend(const Backend&) = delete;
  Backend& operator=(const Backend&) = delete;

  /// @brief Writes one message on its topic, as it is (no validation: fault agents rely on that).
  /// @return ok, invalid_argument (a value the wire type cannot carry), vendor_error. Thread-safe.
  virtual Status write(const Message& message) = 0;
  /// @return "inproc", "cyclonedds" or "fastdds".
  virtual const char* vendor() const noexcept = 0;
  /// @brief The vehicle is now in road segment `k` (BackendConfig::segment_length_m): publish its vehicle_state in
  /// segment k from now on and read segments k-1..k+1. Transport::publish calls it when k changes. Thread-safe.
  /// Default (inproc, or segments off): nothing to do.
  /// @return ok, or the vendor's failure (the backend then stays where it was).
  virtual Status move_to_segment(std::int32_t k) {
    (void)k;
    return Status::ok;
  }
};

/// What a backend factory returns: the backend, or why it could not be made.
using BackendOrError = std::variant<std::unique_ptr<Backend>, Error>;

}  // namespace row::transport
