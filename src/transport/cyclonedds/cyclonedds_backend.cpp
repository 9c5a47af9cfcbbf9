#include "cyclonedds/cyclonedds_backend.hpp"

#include <dds/dds.h>

#include <array>
#include <optional>
#include <string>
#include <utility>

#include "cyclonedds/domain_config.hpp"
#include "cyclonedds/domain_registry.hpp"
#include "cyclonedds/reader_listener.hpp"
#include "cyclonedds/status_mapping.hpp"
#include "cyclonedds/topic_qos.hpp"
#include "cyclonedds/wire_conversion.hpp"

namespace row::transport::cyclonedds {
namespace {

/// Largest domain id whose default RTPS port mapping (7400 + 250 * id + ...) fits in a UDP port.
constexpr int max_domain_id = 232;

/// @return the index of topic `t` in the per-topic arrays.
constexpr std::size_t index_of(Topic t) noexcept { return static_cast<std::size_t>(t); }

/// @return an Error for a QoS or listener object Cyclone could not allocate.
Error allocation_error(const char* what) {
  return Error{Status::vendor_error, std::string{"cyclonedds: cannot allocate "} + what};
}

/// @brief Checks the parts of `config` this backend relies on.
/// @return std::nullopt when usable, otherwise Error{invalid_argument} naming the bad field.
std::optional<Error> check_config(const BackendConfig& config) {
  if (config.domain_id < 0 || config.domain_id > max_domain_id) {
    return Error{Status::invalid_argument,
                 "cyclonedds: domain_id " + std::to_string(config.domain_id) + " is outside 0.." +
                     std::to_string(max_domain_id)};
  }
  if (config.max_instances <= 0) {
    return Error{Status::invalid_argument, "cyclonedds: max_instances must be positive"};
  }
  if (config.liveliness_lease.count() <= 0) {
    return Error{Status::invalid_argument, "cyclonedds: liveliness_lease must be positive"};
  }
  return std::nullopt;
}

/// @return true when `config` asks to read topic `t`.
bool subscribes(const BackendConfig& config, Topic t) {
  if (config.subscriptions.empty()) {
    return true;
  }
  for (const Topic s : config.subscriptions) {
    if (s == t) {
      return true;
    }
  }
  return false;
}

class CycloneBackend final : public Backend {
 public:
  CycloneBackend(DomainLease domain, std::shared_ptr<IncomingQueue> queue) noexcept
      : domain_{std::move(domain)}, queue_{std::move(queue)} {}

  /// Deletes the participant and with it every topic, writer and reader. dds_delete waits for listener callbacks
  /// in progress and blocks new ones, so the ReaderListeners are unused when the members are destroyed; the domain
  /// lease goes last.
  ~CycloneBackend() override {
    if (participant_ > 0) {
      dds_delete(participant_);
    }
  }

  CycloneBackend(const CycloneBackend&) = delete;
  CycloneBackend& operator=(const CycloneBackend&) = delete;

  /// @brief Creates the participant, topics, writers and the subscribed readers.
  /// @return std::nullopt on success, otherwise the Error to return from make_backend.
  std::optional<Error> create_entities(const BackendConfig& config) {
    const QosPtr participant_qos = make_participant_qos(config);
    if (!participant_qos) {
      return allocation_error("participant QoS");
    }
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(config.domain_id), participant_qos.get(),
                                          nullptr);
    if (participant_ < 0) {
      const dds_return_t rc = participant_;
      participant_ = 0;
      Error error = to_error(rc, "cyclonedds: dds_create_participant");
      if (error.status == Status::vendor_error) {
        error.status = Status::unavailable;  // the participant is the first network entity: interfaces, indices
      }
      return error;
    }
    for (std::size_t i = 0; i < topic_count; ++i) {
      if (auto error = create_topic_entities(static_cast<Topic>(i), config)) {
        return error;
      }
    }
    return std::nullopt;
  }

  Status write(const Message& message) override {
    if (!wire_can_carry(message)) {
      return Status::invalid_argument;
    }
    return to_status(write_message(writers_[index_of(topic_of(message))], message));
  }

  const char* vendor() const noexcept override { return "cyclonedds"; }

 private:
  /// @brief Creates topic `t`, its writer and, when subscribed, its reader with a listener.
  /// @return std::nullopt on success, otherwise the Error naming the failed call.
  std::optional<Error> create_topic_entities(Topic t, const BackendConfig& config) {
    const std::size_t i = index_of(t);
    const std::string name = topic_name(t);
    const QosPtr topic_qos = make_topic_qos(t, config);
    const QosPtr writer_qos = make_writer_qos(t, config);
    if (!topic_qos || !writer_qos) {
      return allocation_error("topic QoS");
    }
    topics_[i] = dds_create_topic(participant_, descriptor_of(t), name.c_str(), topic_qos.get(), nullptr);
    if (topics_[i] < 0) {
      return to_error(topics_[i], "cyclonedds: dds_create_topic(" + name + ")");
    }
    writers_[i] = dds_create_writer(participant_, topics_[i], writer_qos.get(), nullptr);
    if (writers_[i] < 0) {
      return to_error(writers_[i], "cyclonedds: dds_create_writer(" + name + ")");
    }
    if (!subscribes(config, t)) {
      return std::nullopt;
    }
    return create_reader(t, config);
  }

  /// @brief Creates the reader of topic `t`; its listener is in place before the first sample can arrive.
  /// @return std::nullopt on success, otherwise the Error naming the failed call.
  std::optional<Error> create_reader(Topic t, const BackendConfig& config) {
    const std::size_t i = index_of(t);
    const QosPtr reader_qos = make_reader_qos(t, config);
    if (!reader_qos) {
      return allocation_error("reader QoS");
    }
    listeners_[i] = std::make_unique<ReaderListener>(t, queue_, !config.partition.empty());
    dds_listener_t* listener = listeners_[i]->make_dds_listener();
    if (listener == nullptr) {
      return allocation_error("listener");
    }
    const dds_entity_t reader = dds_create_reader(participant_, topics_[i], reader_qos.get(), listener);
    dds_delete_listener(listener);  // the reader keeps its own copy
    if (reader < 0) {
      return to_error(reader, std::string{"cyclonedds: dds_create_reader("} + topic_name(t) + ")");
    }
    return std::nullopt;
  }

  DomainLease domain_;  // released last, after the participant is gone
  std::shared_ptr<IncomingQueue> queue_;
  std::array<std::unique_ptr<ReaderListener>, topic_count> listeners_{};
  dds_entity_t participant_ = 0;
  std::array<dds_entity_t, topic_count> topics_{};
  std::array<dds_entity_t, topic_count> writers_{};
};

}  // namespace

BackendOrError make_backend(const BackendConfig& config, std::shared_ptr<IncomingQueue> queue) {
  if (!queue) {
    return Error{Status::invalid_argument, "cyclonedds: the incoming queue is null"};
  }
  if (auto error = check_config(config)) {
    return std::move(*error);
  }
  auto xml = domain_config_xml(config);
  if (auto* error = std::get_if<Error>(&xml)) {
    return std::move(*error);
  }
  auto lease = acquire_domain(config.domain_id, std::get<std::string>(xml));
  if (auto* error = std::get_if<Error>(&lease)) {
    return std::move(*error);
  }
  auto backend = std::make_unique<CycloneBackend>(std::move(std::get<DomainLease>(lease)), std::move(queue));
  if (auto error = backend->create_entities(config)) {
    return std::move(*error);  // ~CycloneBackend deletes whatever was created
  }
  return std::unique_ptr<Backend>{std::move(backend)};
}

}  // namespace row::transport::cyclonedds
