#include "cyclonedds/cyclonedds_backend.hpp"

#include <dds/dds.h>

#include <array>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>

#include "cyclonedds/domain_config.hpp"
#include "cyclonedds/domain_registry.hpp"
#include "cyclonedds/reader_listener.hpp"
#include "cyclonedds/status_mapping.hpp"
#include "cyclonedds/topic_qos.hpp"
#include "cyclonedds/wire_conversion.hpp"
#include "row/transport/config_checks.hpp"
#include "row/transport/segments.hpp"

namespace row::transport::cyclonedds {
namespace {

/// @return the index of topic `t` in the per-topic arrays.
constexpr std::size_t index_of(Topic t) noexcept { return static_cast<std::size_t>(t); }

/// @return an Error for a QoS or listener object Cyclone could not allocate.
Error allocation_error(const char* what) {
  return Error{Status::vendor_error, std::string{"cyclonedds: cannot allocate "} + what};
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
  CycloneBackend(DomainLease domain, std::shared_ptr<IncomingQueue> queue)
      : domain_{std::move(domain)}, queue_{std::move(queue)}, segment_peers_{queue_} {}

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
    config_ = config;
    segmented_ = config.segment_length_m > 0.0;
    const QosPtr participant_qos = make_participant_qos(config);
    if (!participant_qos) {
      return allocation_error("participant QoS");
    }
    participant_ =
        dds_create_participant(static_cast<dds_domainid_t>(config.domain_id), participant_qos.get(), nullptr);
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
    if (segmented_ && topic_of(message) == Topic::vehicle_state) {
      return write_in_segment(message);
    }
    return to_status(write_message(writers_[index_of(topic_of(message))], message));
  }

  const char* vendor() const noexcept override { return "cyclonedds"; }

  /// @brief Cyclone 0.10 cannot change the PARTITION of an existing writer or reader, so: a writer per segment
  /// written (the new one is made, and written to, before the old one is deleted: SegmentHandover) and a reader per
  /// segment read (the new neighbour's reader is made before the one out of range is deleted).
  Status move_to_segment(std::int32_t k) override {
    if (!segmented_) {
      return Status::ok;
    }
    const std::lock_guard<std::mutex> lock{segment_mutex_};
    if (!handover_.move_needed(k)) {
      return Status::ok;
    }
    if (state_writers_.count(k) == 0) {
      const QosPtr qos = make_segment_writer_qos(config_, k);
      if (!qos) {
        return Status::vendor_error;
      }
      const dds_entity_t writer =
          dds_create_writer(participant_, topics_[index_of(Topic::vehicle_state)], qos.get(), nullptr);
      if (writer < 0) {
        return to_status(writer);
      }
      state_writers_.emplace(k, writer);
    }
    handover_.moved_to(k);
    if (subscribes(config_, Topic::vehicle_state)) {
      handover_.readers_begin();  // until every reader of the new range is there (a failed move is retried)
      for (const std::int32_t j : segments_read(k)) {
        if (state_readers_.count(j) == 0) {
          if (const Status s = create_segment_reader(j); s != Status::ok) {
            return s;  // the writer moved already; the next call retries the missing readers
          }
        }
      }
      for (auto it = state_readers_.begin(); it != state_readers_.end();) {
        if (reads_segment(k, it->first)) {
          ++it;
          continue;
        }
        dds_delete(it->second.reader);  // waits for its listener's callbacks; none runs after this
        segment_peers_.drop_segment(it->first);
        it = state_readers_.erase(it);
      }
      handover_.readers_done();
    }
    return Status::ok;
  }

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
    if (segmented_ && t == Topic::vehicle_state) {
      return std::nullopt;  // the segment writers and readers come with move_to_segment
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

  /// @brief Writes a VehicleState with the writer of the current segment, then deletes the writers of the segments
  /// whose hand-over is over (SegmentHandover). @return unavailable before the first move_to_segment.
  Status write_in_segment(const Message& message) {
    const std::lock_guard<std::mutex> lock{segment_mutex_};
    const auto segment = handover_.current();
    if (!segment) {
      return Status::unavailable;
    }
    const Status s = to_status(write_message(state_writers_.at(*segment), message));
    for (const std::int32_t left : handover_.wrote()) {
      if (auto w = state_writers_.find(left); w != state_writers_.end()) {
        dds_delete(w->second);  // disposes its instance in that segment's readers (autodispose)
        state_writers_.erase(w);
      }
    }
    return s;
  }

  /// @brief Creates the vehicle_state reader of segment `j` (called with segment_mutex_ held).
  Status create_segment_reader(std::int32_t j) {
    const QosPtr qos = make_segment_reader_qos(config_, j);
    if (!qos) {
      return Status::vendor_error;
    }
    SegmentReader r;
    r.listener = std::make_unique<ReaderListener>(queue_, !config_.partition.empty(), &segment_peers_, j);
    dds_listener_t* listener = r.listener->make_dds_listener();
    if (listener == nullptr) {
      return Status::vendor_error;
    }
    r.reader = dds_create_reader(participant_, topics_[index_of(Topic::vehicle_state)], qos.get(), listener);
    dds_delete_listener(listener);
    if (r.reader < 0) {
      return to_status(r.reader);
    }
    state_readers_.emplace(j, std::move(r));
    return Status::ok;
  }

  struct SegmentReader {
    dds_entity_t reader = 0;
    std::unique_ptr<ReaderListener> listener;  // outlives the reader (deleted after it, or with the participant)
  };

  DomainLease domain_;  // released last, after the participant is gone
  std::shared_ptr<IncomingQueue> queue_;
  SegmentPeers segment_peers_;  // outlives every segment reader's listener
  BackendConfig config_;
  bool segmented_ = false;
  std::mutex segment_mutex_;  // guards the members below
  SegmentHandover handover_;
  std::map<std::int32_t, dds_entity_t> state_writers_;  // segment -> its vehicle_state writer
  std::map<std::int32_t, SegmentReader> state_readers_;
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
  if (auto error = check_config(config, "cyclonedds")) {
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
