#include "fastdds_backend.hpp"

#include <array>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "duration.hpp"
#include "guarded_type.hpp"
#include "participant_setup.hpp"
#include "reader_listener.hpp"
#include "row/transport/config_checks.hpp"
#include "row/transport/segments.hpp"
#include "row_fastdds_wire/messagesPubSubTypes.h"
#include "status_mapping.hpp"
#include "topic_qos.hpp"
#include "wire_conversion.hpp"
#include "writer_partitions.hpp"

namespace row::transport::fastdds {
namespace dds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace {

/// How long a closing backend waits for its reliable samples to be acknowledged, at most (a peer that died and is
/// not yet removed never acknowledges).
constexpr int linger_ms = 500;

/// @return every Topic, in enum order.
constexpr std::array<Topic, topic_count> all_topics{Topic::vehicle_state,  Topic::merge_intent, Topic::merge_request,
                                                    Topic::merge_response, Topic::merge_status, Topic::clock_tick,
                                                    Topic::step_report};

/// @return the type support (fastddsgen's PubSubType) of a topic's wire type.
dds::TypeSupport type_support(Topic topic) {
  switch (topic) {
    case Topic::vehicle_state: return dds::TypeSupport(new GuardedType<wire::VehicleStatePubSubType>());
    case Topic::merge_intent: return dds::TypeSupport(new GuardedType<wire::MergeIntentPubSubType>());
    case Topic::merge_request: return dds::TypeSupport(new GuardedType<wire::MergeRequestPubSubType>());
    case Topic::merge_response: return dds::TypeSupport(new GuardedType<wire::MergeResponsePubSubType>());
    case Topic::merge_status: return dds::TypeSupport(new GuardedType<wire::MergeStatusPubSubType>());
    case Topic::clock_tick: return dds::TypeSupport(new GuardedType<wire::ClockTickPubSubType>());
    case Topic::step_report: return dds::TypeSupport(new GuardedType<wire::StepReportPubSubType>());
  }
  return dds::TypeSupport();
}

/// @return one flag per topic: whether `subscriptions` (empty: all) asks for a reader.
std::array<bool, topic_count> subscribed_topics(const std::vector<Topic>& subscriptions) {
  std::array<bool, topic_count> wanted{};
  for (Topic t : all_topics) wanted[static_cast<std::size_t>(t)] = subscriptions.empty();
  for (Topic t : subscriptions) wanted[static_cast<std::size_t>(t)] = true;
  return wanted;
}

/// One participant with a writer for every topic and the subscribed readers.
class FastddsBackend final : public Backend {
 public:
  explicit FastddsBackend(std::shared_ptr<IncomingQueue> queue) : queue_(std::move(queue)) {}

  /// Gives the reliable writers up to linger_ms to have their last samples acknowledged (Fast DDS drops what is
  /// unacknowledged when a writer is deleted, such as the last report of a process that exits), then deletes every
  /// entity (which stops every listener callback) and the participant; the listeners go last.
  ~FastddsBackend() override {
    if (participant_ == nullptr) return;
    if (publisher_ != nullptr) {
      (void)publisher_->wait_for_acknowledgments(to_duration(std::chrono::milliseconds{linger_ms}));
    }
    (void)participant_->delete_contained_entities();
    (void)dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  FastddsBackend(const FastddsBackend&) = delete;
  FastddsBackend& operator=(const FastddsBackend&) = delete;

  /// @brief Creates the participant and its entities.
  /// @return nothing on success, else why it failed (the destructor then deletes what was made).
  std::optional<Error> open(const BackendConfig& config, const dds::DomainParticipantQos& participant_qos);

  /// @brief Converts `message` and writes it with its topic's writer. Thread-safe (Fast DDS writers are).
  /// @return ok; invalid_argument for a key string longer than max_key_length (or a valueless variant); otherwise
  ///         to_status() of DataWriter::write (for example unavailable when the instance limit is reached).
  Status write(const Message& message) override {
    if (message.valueless_by_exception()) return Status::invalid_argument;
    if (segmented_ && topic_of(message) == Topic::vehicle_state) {
      if (!key_fits(message)) return Status::invalid_argument;
      return write_in_segment(std::get<VehicleState>(message));
    }
    dds::DataWriter* writer = writers_[message.index()];
    if (writer == nullptr) return Status::not_supported;
    if (!key_fits(message)) return Status::invalid_argument;
    return std::visit(
        [writer](const auto& value) {
          auto sample = to_wire(value);
          return to_status(writer->write(&sample, dds::HANDLE_NIL));
        },
        message);
  }

  const char* vendor() const noexcept override { return "fastdds"; }

  /// @brief Road segments, the same way as the Cyclone DDS adapter (docs/transport.md): a publisher (PARTITION
  /// s<k>.<id>) and vehicle_state writer per segment written, the new one made and written to at once, the old one
  /// deleted SegmentHandover::handover_writes samples later; a subscriber (PARTITION s<j>, s<j>.*) with the
  /// vehicle_state reader and its watch reader per segment read, the new neighbour's made before the one out of range
  /// is deleted. Their peer events go through SegmentPeers. (Publisher::set_qos of PARTITION, which Fast DDS 2.9
  /// allows, deadlocked inside Fast DDS, in PDP::addWriterProxyData, with several participants in one process: not
  /// used.)
  Status move_to_segment(std::int32_t k) override;

 private:
  /// One segment's vehicle_state writer, or one segment's readers.
  struct SegmentWriter {
    dds::Publisher* publisher = nullptr;
    dds::DataWriter* writer = nullptr;
  };
  struct SegmentReaders {
    dds::Subscriber* subscriber = nullptr;
    std::unique_ptr<ReaderListener> listener;
  };
  /// @brief Writes `state` in the current segment, then deletes the writers whose hand-over is over.
  Status write_in_segment(const VehicleState& state);
  /// @brief Makes segment `j`'s subscriber and readers (segment_mutex_ held). @return ok or why not.
  Status open_segment_readers(std::int32_t j);
  /// @brief Deletes a segment's publisher and writer, or its subscriber and readers.
  void close(SegmentWriter& w);
  void close(SegmentReaders& r);

  /// @return nothing, or why the type, topic and writer of `topic` (and its reader if `with_reader`) failed.
  std::optional<Error> open_topic(Topic topic, const BackendConfig& config, bool with_reader);

  std::shared_ptr<IncomingQueue> queue_;
  WriterPartitions partitions_;  // the participant's listener: outlives the participant (see destructor)
  std::array<std::unique_ptr<ReaderListener>, topic_count> listeners_;  // outlive the readers (see destructor)
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  std::array<dds::DataWriter*, topic_count> writers_{};
  BackendConfig config_;
  bool segmented_ = false;
  bool subscribes_state_ = false;
  dds::Topic* state_topic_ = nullptr;  // the vehicle_state topic, when segmented
  SegmentPeers segment_peers_{queue_};
  std::mutex segment_mutex_;  // guards the members below
  SegmentHandover handover_;
  std::map<std::int32_t, SegmentWriter> state_writers_;   // segment -> its vehicle_state writer
  std::map<std::int32_t, SegmentReaders> state_readers_;  // segment read -> its readers
  /// Listeners of deleted segment readers: kept until the participant is gone, in case Fast DDS still runs a
  /// callback of theirs (a few hundred bytes per segment ever read).
  std::vector<std::unique_ptr<ReaderListener>> retired_listeners_;
};

Status FastddsBackend::write_in_segment(const VehicleState& state) {
  const std::lock_guard<std::mutex> lock(segment_mutex_);
  const auto segment = handover_.current();
  if (!segment) return Status::unavailable;  // before the first move_to_segment
  auto sample = to_wire(state);
  const Status s = to_status(state_writers_.at(*segment).writer->write(&sample, dds::HANDLE_NIL));
  for (const std::int32_t left : handover_.wrote()) {
    if (auto w = state_writers_.find(left); w != state_writers_.end()) {
      close(w->second);
      state_writers_.erase(w);
    }
  }
  return s;
}

void FastddsBackend::close(SegmentWriter& w) {
  if (w.publisher == nullptr) return;
  (void)w.publisher->delete_contained_entities();
  (void)participant_->delete_publisher(w.publisher);
  w = SegmentWriter{};
}

void FastddsBackend::close(SegmentReaders& r) {
  if (r.subscriber != nullptr) {
    (void)r.subscriber->delete_contained_entities();
    (void)participant_->delete_subscriber(r.subscriber);
    r.subscriber = nullptr;
  }
  if (r.listener) retired_listeners_.push_back(std::move(r.listener));
}

Status FastddsBackend::open_segment_readers(std::int32_t j) {
  dds::SubscriberQos qos = dds::SUBSCRIBER_QOS_DEFAULT;
  for (const std::string& name : segment_reader_partitions(j)) qos.partition().push_back(name.c_str());
  SegmentReaders r;
  r.listener = std::make_unique<ReaderListener>(participant_->guid().guidPrefix, queue_,
                                                config_.partition.empty() ? nullptr : &partitions_, &segment_peers_, j);
  r.subscriber = participant_->create_subscriber(qos, nullptr, dds::StatusMask::none());
  if (r.subscriber == nullptr) return Status::vendor_error;
  dds::DataReader* reader = r.subscriber->create_datareader(state_topic_, reader_qos(Topic::vehicle_state, config_),
                                                            r.listener.get(), r.listener->status_mask());
  dds::DataReader* watch = reader == nullptr
                               ? nullptr
                               : r.subscriber->create_datareader(state_topic_, watch_reader_qos(config_),
                                                                 r.listener.get(), ReaderListener::watch_status_mask());
  if (watch == nullptr) {
    close(r);
    return Status::vendor_error;
  }
  state_readers_.emplace(j, std::move(r));
  return Status::ok;
}

Status FastddsBackend::move_to_segment(std::int32_t k) {
  if (!segmented_) return Status::ok;
  const std::lock_guard<std::mutex> lock(segment_mutex_);
  if (!handover_.move_needed(k)) return Status::ok;
  if (state_writers_.count(k) == 0) {
    dds::PublisherQos qos = dds::PUBLISHER_QOS_DEFAULT;
    const std::string name = segment_writer_partition(k, config_.partition);
    qos.partition().push_back(name.c_str());
    SegmentWriter w;
    w.publisher = participant_->create_publisher(qos, nullptr, dds::StatusMask::none());
    if (w.publisher == nullptr) return Status::vendor_error;
    w.writer = w.publisher->create_datawriter(state_topic_, writer_qos(Topic::vehicle_state, config_), nullptr,
                                              dds::StatusMask::none());
    if (w.writer == nullptr) {
      close(w);
      return config_.security.enabled() ? Status::unavailable : Status::vendor_error;
    }
    state_writers_.emplace(k, w);
  }
  handover_.moved_to(k);
  if (!subscribes_state_) return Status::ok;
  handover_.readers_begin();  // until every reader of the new range is there (a failed move is retried)
  for (const std::int32_t j : segments_read(k)) {
    if (state_readers_.count(j) == 0) {
      if (const Status s = open_segment_readers(j); s != Status::ok) return s;
    }
  }
  for (auto it = state_readers_.begin(); it != state_readers_.end();) {
    if (reads_segment(k, it->first)) {
      ++it;
      continue;
    }
    close(it->second);
    segment_peers_.drop_segment(it->first);
    it = state_readers_.erase(it);
  }
  handover_.readers_done();
  return Status::ok;
}

std::optional<Error> FastddsBackend::open(const BackendConfig& config,
                                          const dds::DomainParticipantQos& participant_qos) {
  config_ = config;
  segmented_ = config.segment_length_m > 0.0;
  // A partitioned backend learns the partition of each remote writer from the participant's discovery callback.
  participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<dds::DomainId_t>(config.domain_id), participant_qos,
      config.partition.empty() ? nullptr : &partitions_, dds::StatusMask::none());
  if (participant_ == nullptr) {
    return Error{
        Status::unavailable,
        "fastdds: could not create a participant on domain " + std::to_string(config.domain_id) +
            (config.security.enabled() ? " (DDS Security refused the identity, permissions or governance)" : "")};
  }
  // Partitions: writers publish in the backend's own partition, readers read every partition ("*").
  dds::PublisherQos publisher_qos = dds::PUBLISHER_QOS_DEFAULT;
  dds::SubscriberQos subscriber_qos = dds::SUBSCRIBER_QOS_DEFAULT;
  if (!config.partition.empty()) {
    publisher_qos.partition().push_back(config.partition.c_str());
    subscriber_qos.partition().push_back("*");
  }
  publisher_ = participant_->create_publisher(publisher_qos, nullptr, dds::StatusMask::none());
  subscriber_ = participant_->create_subscriber(subscriber_qos, nullptr, dds::StatusMask::none());
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    return Error{Status::vendor_error, "fastdds: could not create the publisher or the subscriber"};
  }
  const std::array<bool, topic_count> wanted = subscribed_topics(config.subscriptions);
  for (Topic t : all_topics) {
    if (auto error = open_topic(t, config, wanted[static_cast<std::size_t>(t)])) return error;
  }
  return std::nullopt;
}

std::optional<Error> FastddsBackend::open_topic(Topic topic, const BackendConfig& config, bool with_reader) {
  const std::string name = topic_name(topic);
  dds::TypeSupport type = type_support(topic);
  const std::string type_name = type.get_type_name();
  if (const ReturnCode rc = participant_->register_type(type); rc != ReturnCode::RETCODE_OK) {
    return Error{Status::vendor_error,
                 "fastdds: could not register type " + type_name + " (" + to_string(to_status(rc)) + ")"};
  }
  dds::Topic* dds_topic = participant_->create_topic(name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (dds_topic == nullptr) return Error{Status::vendor_error, "fastdds: could not create topic " + name};

  const std::size_t index = static_cast<std::size_t>(topic);
  if (segmented_ && topic == Topic::vehicle_state) {
    // Its publishers, writers, subscribers and readers come with move_to_segment.
    state_topic_ = dds_topic;
    subscribes_state_ = with_reader;
    return std::nullopt;
  }
  writers_[index] =
      publisher_->create_datawriter(dds_topic, writer_qos(topic, config), nullptr, dds::StatusMask::none());
  if (writers_[index] == nullptr) {
    // With DDS Security the usual reason is the permissions (publishing outside the granted partitions or topics).
    return Error{config.security.enabled() ? Status::unavailable : Status::vendor_error,
                 "fastdds: could not create the writer of " + name +
                     (config.security.enabled() ? " in partition '" + config.partition + "' (not allowed by security?)"
                                                : std::string{})};
  }
  if (!with_reader) return std::nullopt;

  listeners_[index] = std::make_unique<ReaderListener>(topic, participant_->guid().guidPrefix, queue_,
                                                       config.partition.empty() ? nullptr : &partitions_);
  dds::DataReader* reader = subscriber_->create_datareader(dds_topic, reader_qos(topic, config),
                                                           listeners_[index].get(), listeners_[index]->status_mask());
  if (reader == nullptr) return Error{Status::vendor_error, "fastdds: could not create the reader of " + name};
  if (topic != Topic::vehicle_state) return std::nullopt;
  // The watch reader: same listener, deadline misses only (topic_qos.hpp says why it is a reader of its own).
  dds::DataReader* watch = subscriber_->create_datareader(dds_topic, watch_reader_qos(config), listeners_[index].get(),
                                                          ReaderListener::watch_status_mask());
  if (watch == nullptr) return Error{Status::vendor_error, "fastdds: could not create the watch reader of " + name};
  return std::nullopt;
}

}  // namespace

BackendOrError make_backend(const BackendConfig& config, std::shared_ptr<IncomingQueue> queue) {
  if (!queue) return Error{Status::invalid_argument, "fastdds: no incoming queue"};
  if (auto error = check_config(config, "fastdds")) return *error;
  auto qos = participant_qos(config);
  if (auto* error = std::get_if<Error>(&qos)) return *error;
  auto backend = std::make_unique<FastddsBackend>(std::move(queue));
  if (auto error = backend->open(config, std::get<dds::DomainParticipantQos>(qos))) return *error;
  return std::unique_ptr<Backend>(std::move(backend));
}

}  // namespace row::transport::fastdds
