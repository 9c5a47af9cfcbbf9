// The raw ping-pong on Cyclone DDS 0.10 (C API): raw_pingpong.hpp says what it measures.
#include <dds/dds.h>

#include <array>
#include <string>

#include "bench/monotonic.hpp"
#include "bench/raw_cyclonedds.hpp"
#include "bench/raw_reply_slot.hpp"
#include "messages.h"
#include "row/transport/backend.hpp"

namespace row::bench {
namespace {

constexpr const char* ping_topic = "row_bench_ping";
constexpr const char* pong_topic = "row_bench_pong";
/// Samples taken per dds_take call.
constexpr std::size_t take_batch = 16;

/// The QoS of the negotiation topics, as the adapter sets them (src/transport/cyclonedds/topic_qos.cpp).
dds_qos_t* negotiation_qos() {
  const transport::TopicQos q = transport::qos_of(Topic::merge_request);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, q.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_MSECS(100));
  dds_qset_durability(qos, q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, q.depth);
  dds_qset_resource_limits(qos, DDS_LENGTH_UNLIMITED, transport::BackendConfig{}.max_instances, q.depth);
  dds_qset_ignorelocal(qos, DDS_IGNORELOCAL_PARTICIPANT);
  return qos;
}

/// One participant on its own domain handle, with one writer and one reader; deletes both on destruction.
class Endpoint {
 public:
  Endpoint() = default;
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;
  ~Endpoint() {
    if (participant_ > 0) dds_delete(participant_);  // waits for callbacks in progress
    if (domain_ > 0) dds_delete(domain_);
  }

  /// @brief Writes on `out` (of `out_type`), reads `in` (of `in_type`) with `on_data` as its listener.
  /// @return "" or what failed.
  std::string open(int domain, const char* out, const dds_topic_descriptor_t* out_type, const char* in,
                   const dds_topic_descriptor_t* in_type, dds_on_data_available_fn on_data, void* arg) {
    domain_ = dds_create_domain(static_cast<dds_domainid_t>(domain), cyclonedds_loopback_xml);
    if (domain_ < 0) return std::string{"dds_create_domain: "} + dds_strretcode(domain_);
    participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr);
    if (participant_ < 0) return std::string{"dds_create_participant: "} + dds_strretcode(participant_);
    dds_qos_t* qos = negotiation_qos();
    const dds_entity_t out_topic = dds_create_topic(participant_, out_type, out, qos, nullptr);
    const dds_entity_t in_topic = dds_create_topic(participant_, in_type, in, qos, nullptr);
    writer_ = out_topic < 0 ? out_topic : dds_create_writer(participant_, out_topic, qos, nullptr);
    dds_listener_t* listener = dds_create_listener(arg);
    dds_lset_data_available(listener, on_data);
    const dds_entity_t reader = in_topic < 0 ? in_topic : dds_create_reader(participant_, in_topic, qos, listener);
    dds_delete_listener(listener);
    dds_delete_qos(qos);
    if (writer_ < 0) return std::string{"dds_create_writer: "} + dds_strretcode(writer_);
    if (reader < 0) return std::string{"dds_create_reader: "} + dds_strretcode(reader);
    return {};
  }

  dds_entity_t writer() const noexcept { return writer_; }

 private:
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
  dds_entity_t writer_ = 0;
};

/// @brief Takes every sample of `reader` (loaned) and calls `each` with the valid ones.
template <typename Sample, typename Each>
void take_all(dds_entity_t reader, Each each) {
  std::array<void*, take_batch> samples{};
  std::array<dds_sample_info_t, take_batch> infos{};
  for (;;) {
    samples[0] = nullptr;
    const dds_return_t n = dds_take(reader, samples.data(), infos.data(), take_batch, take_batch);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[static_cast<std::size_t>(i)].valid_data)
        each(*static_cast<const Sample*>(samples[static_cast<std::size_t>(i)]));
    }
    dds_return_loan(reader, samples.data(), n);
    if (static_cast<std::size_t>(n) < take_batch) return;
  }
}

class CyclonePinger final : public RawPinger {
 public:
  std::string open(int domain) {
    return endpoint_.open(domain, ping_topic, &row_wire_MergeRequest_desc, pong_topic, &row_wire_MergeResponse_desc,
                          &CyclonePinger::on_pong, this);
  }

  std::optional<std::int64_t> ping(std::uint64_t id, std::chrono::nanoseconds timeout) override {
    row_wire_MergeRequest r{};
    r.version = protocol_version;
    r.from_id = from_.data();
    r.request_id = id;
    r.to_id = to_.data();
    r.target_lane = 2;
    r.sent_at_ns = monotonic_now().count();
    r.gap_m = 50.0;
    if (dds_write(endpoint_.writer(), &r) < 0) return std::nullopt;
    return replies_.await(id, timeout);
  }

 private:
  static void on_pong(dds_entity_t reader, void* arg) {
    auto* self = static_cast<CyclonePinger*>(arg);
    take_all<row_wire_MergeResponse>(
        reader, [self](const row_wire_MergeResponse& a) { self->replies_.arrive(a.request_id, a.sent_at_ns); });
  }

  std::string from_{raw_requester_id};
  std::string to_{raw_responder_id};
  ReplySlot replies_;
  Endpoint endpoint_;  // last: deleted first, so no callback reaches the members above after they are gone
};

class CycloneEcho final : public RawEcho {
 public:
  std::string open(int domain) {
    return endpoint_.open(domain, pong_topic, &row_wire_MergeResponse_desc, ping_topic, &row_wire_MergeRequest_desc,
                          &CycloneEcho::on_ping, this);
  }

 private:
  static void on_ping(dds_entity_t reader, void* arg) {
    auto* self = static_cast<CycloneEcho*>(arg);
    take_all<row_wire_MergeRequest>(reader, [self](const row_wire_MergeRequest& r) {
      row_wire_MergeResponse a{};
      a.version = protocol_version;
      a.from_id = self->from_.data();
      a.request_id = r.request_id;
      a.to_id = self->to_.data();
      a.decision = 0;
      a.reason = 0;
      a.sent_at_ns = monotonic_now().count();
      (void)dds_write(self->endpoint_.writer(), &a);
    });
  }

  std::string from_{raw_responder_id};
  std::string to_{raw_requester_id};
  Endpoint endpoint_;
};

}  // namespace

std::unique_ptr<RawPinger> make_cyclonedds_pinger(int domain, std::string& error) {
  auto p = std::make_unique<CyclonePinger>();
  error = p->open(domain);
  if (!error.empty()) return nullptr;
  return p;
}

std::unique_ptr<RawEcho> make_cyclonedds_echo(int domain, std::string& error) {
  auto e = std::make_unique<CycloneEcho>();
  error = e->open(domain);
  if (!error.empty()) return nullptr;
  return e;
}

}  // namespace row::bench
