// The raw ping-pong on Fast DDS 2.9 (DDS API): raw_pingpong.hpp says what it measures.
#include "bench/raw_fastdds.hpp"

#include <fastrtps/utils/IPLocator.h>

#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>

#include "bench/monotonic.hpp"
#include "bench/raw_reply_slot.hpp"
#include "row/transport/backend.hpp"
#include "row_fastdds_wire/messagesPubSubTypes.h"

namespace row::bench {
namespace {
namespace dds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

constexpr const char* ping_topic = "row_bench_ping";
constexpr const char* pong_topic = "row_bench_pong";
/// The profile of config/fastdds-loopback.xml, and the adapter's heartbeat and NACK timings
/// (src/transport/fastdds/topic_qos.hpp, topic_qos.cpp).
constexpr const char* profile_name = "row_participant";
constexpr std::int32_t heartbeat_ms = 20;

/// @return the participant QoS of the project's profile (loaded once per process, as the adapter does).
bool profile_qos(dds::DomainParticipantQos& qos) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  if (factory->get_participant_qos_from_profile(profile_name, qos) == ReturnCode::RETCODE_OK) return true;
  (void)factory->load_XML_profiles_string(fastdds_loopback_xml, std::strlen(fastdds_loopback_xml));
  return factory->get_participant_qos_from_profile(profile_name, qos) == ReturnCode::RETCODE_OK;
}

/// The QoS of the negotiation topics (qos_of), as the adapter sets them on writers and readers.
template <typename Qos>
void negotiation_qos(Qos& qos) {
  const transport::TopicQos q = transport::qos_of(Topic::merge_request);
  const std::int32_t instances = transport::BackendConfig{}.max_instances;
  qos.reliability().kind = q.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = q.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = q.depth;
  qos.resource_limits().max_instances = instances;
  qos.resource_limits().max_samples_per_instance = q.depth;
  qos.resource_limits().max_samples = instances * q.depth;
  qos.resource_limits().allocated_samples = q.depth;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  qos.data_sharing().off();
}

/// A reader callback that hands every valid sample of type `Wire` to `each`.
template <typename Wire>
class TakeAll final : public dds::DataReaderListener {
 public:
  explicit TakeAll(std::function<void(const Wire&)> each) : each_(std::move(each)) {}
  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode::RETCODE_OK) {
      if (info.valid_data) each_(sample_);
    }
  }

 private:
  std::function<void(const Wire&)> each_;
  Wire sample_;
};

/// One participant with a writer of `Out` and a reader of `In`; deletes everything on destruction.
template <typename OutType, typename InType, typename In>
class Endpoint {
 public:
  explicit Endpoint(std::function<void(const In&)> each) : listener_(std::move(each)) {}
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;
  ~Endpoint() {
    if (participant_ == nullptr) return;
    (void)participant_->delete_contained_entities();  // stops the listener's callbacks
    (void)dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  /// @return "" or which entity could not be made.
  std::string open(int domain, const char* name, const char* out, const char* in) {
    dds::DomainParticipantQos pqos;
    if (!profile_qos(pqos)) return "the profile row_participant (config/fastdds-loopback.xml) did not load";
    pqos.name(name);
    // As the adapter does (src/transport/fastdds/participant_setup.cpp): Fast DDS 2.9.1 would send to a multicast
    // initial peer without a port on unicast ports; give it the domain's SPDP multicast port.
    const auto& ports = pqos.wire_protocol().port;
    for (auto& peer : pqos.wire_protocol().builtin.initialPeersList) {
      if (peer.port == 0 && eprosima::fastrtps::rtps::IPLocator::isMulticast(peer)) {
        peer.port = ports.portBase + ports.domainIDGain * static_cast<std::uint32_t>(domain) + ports.offsetd0;
      }
    }
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
        static_cast<dds::DomainId_t>(domain), pqos, nullptr, dds::StatusMask::none());
    if (participant_ == nullptr) return "create_participant failed";
    dds::TypeSupport out_type(new OutType());
    dds::TypeSupport in_type(new InType());
    if (participant_->register_type(out_type) != ReturnCode::RETCODE_OK ||
        participant_->register_type(in_type) != ReturnCode::RETCODE_OK) {
      return "register_type failed";
    }
    dds::Topic* out_topic = participant_->create_topic(out, out_type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    dds::Topic* in_topic = participant_->create_topic(in, in_type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    dds::Publisher* publisher = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    dds::Subscriber* subscriber = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (out_topic == nullptr || in_topic == nullptr || publisher == nullptr || subscriber == nullptr) {
      return "create_topic / create_publisher / create_subscriber failed";
    }
    dds::DataWriterQos wqos = dds::DATAWRITER_QOS_DEFAULT;
    negotiation_qos(wqos);
    wqos.representation().m_value = {dds::XCDR_DATA_REPRESENTATION};
    wqos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t{0, heartbeat_ms * 1000000u};
    wqos.reliable_writer_qos().times.nackResponseDelay = eprosima::fastrtps::Duration_t{0, 1000000u};
    writer_ = publisher->create_datawriter(out_topic, wqos, nullptr, dds::StatusMask::none());
    dds::DataReaderQos rqos = dds::DATAREADER_QOS_DEFAULT;
    negotiation_qos(rqos);
    rqos.type_consistency().representation.m_value = {dds::XCDR_DATA_REPRESENTATION};
    rqos.reliable_reader_qos().times.heartbeatResponseDelay = eprosima::fastrtps::Duration_t{0, 1000000u};
    dds::DataReader* reader =
        subscriber->create_datareader(in_topic, rqos, &listener_, dds::StatusMask::data_available());
    if (writer_ == nullptr || reader == nullptr) return "create_datawriter / create_datareader failed";
    return {};
  }

  dds::DataWriter* writer() const noexcept { return writer_; }

 private:
  TakeAll<In> listener_;
  dds::DomainParticipant* participant_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
};

using PingerEndpoint = Endpoint<wire::MergeRequestPubSubType, wire::MergeResponsePubSubType, wire::MergeResponse>;
using EchoEndpoint = Endpoint<wire::MergeResponsePubSubType, wire::MergeRequestPubSubType, wire::MergeRequest>;

class FastddsPinger final : public RawPinger {
 public:
  FastddsPinger()
      : endpoint_([this](const wire::MergeResponse& a) { replies_.arrive(a.request_id(), a.sent_at_ns()); }) {}
  std::string open(int domain) { return endpoint_.open(domain, "bench_pinger", ping_topic, pong_topic); }

  std::optional<std::int64_t> ping(std::uint64_t id, std::chrono::nanoseconds timeout) override {
    request_.version(protocol_version);
    request_.from_id(raw_requester_id);
    request_.request_id(id);
    request_.to_id(raw_responder_id);
    request_.target_lane(2);
    request_.sent_at_ns(monotonic_now().count());
    request_.gap_m(50.0);
    if (endpoint_.writer()->write(&request_, dds::HANDLE_NIL) != ReturnCode::RETCODE_OK) return std::nullopt;
    return replies_.await(id, timeout);
  }

 private:
  ReplySlot replies_;
  wire::MergeRequest request_;
  PingerEndpoint endpoint_;  // last: deleted first, so no callback outlives the slot
};

class FastddsEcho final : public RawEcho {
 public:
  FastddsEcho()
      : endpoint_([this](const wire::MergeRequest& r) {
          response_.version(protocol_version);
          response_.from_id(raw_responder_id);
          response_.request_id(r.request_id());
          response_.to_id(raw_requester_id);
          response_.decision(0);
          response_.reason(0);
          response_.sent_at_ns(monotonic_now().count());
          (void)endpoint_.writer()->write(&response_, dds::HANDLE_NIL);
        }) {}
  std::string open(int domain) { return endpoint_.open(domain, "bench_echo", pong_topic, ping_topic); }

 private:
  wire::MergeResponse response_;  // written on the listener thread only
  EchoEndpoint endpoint_;
};

}  // namespace

std::unique_ptr<RawPinger> make_fastdds_pinger(int domain, std::string& error) {
  auto p = std::make_unique<FastddsPinger>();
  error = p->open(domain);
  if (!error.empty()) return nullptr;
  return p;
}

std::unique_ptr<RawEcho> make_fastdds_echo(int domain, std::string& error) {
  auto e = std::make_unique<FastddsEcho>();
  error = e->open(domain);
  if (!error.empty()) return nullptr;
  return e;
}

}  // namespace row::bench
