#include "row/transport/transport.hpp"

#include <numeric>
#include <utility>

#include "row/transport/backend_factory.hpp"
#include "row/transport/segments.hpp"

namespace row::transport {

std::uint64_t TransportStats::refused_total() const noexcept {
  return std::accumulate(refused.begin(), refused.end(), std::uint64_t{0});
}

IncomingQueue::WakeFilter wake_on_negotiation_for(VehicleId self) {
  return [self = std::move(self)](const Incoming& item) {
    const auto* message = std::get_if<Message>(&item);
    if (message == nullptr) return false;
    if (const auto* request = std::get_if<MergeRequest>(message)) return request->to == self;
    if (const auto* response = std::get_if<MergeResponse>(message)) return response->to == self;
    return false;
  };
}

Transport::Transport(std::unique_ptr<Backend> backend, std::shared_ptr<IncomingQueue> queue, ValidationLimits limits,
                     double segment_length_m)
    : backend_(std::move(backend)), queue_(std::move(queue)), limits_(limits), segment_length_m_(segment_length_m) {}

TransportOrError Transport::open(std::string_view vendor, const BackendConfig& config, std::shared_ptr<InprocBus> bus,
                                 ValidationLimits limits) {
  auto queue = std::make_shared<IncomingQueue>();
  auto made = make_backend(vendor, config, queue, std::move(bus));
  if (auto* error = std::get_if<Error>(&made)) return std::move(*error);
  return std::make_unique<Transport>(std::move(std::get<std::unique_ptr<Backend>>(made)), std::move(queue), limits,
                                     config.segment_length_m);
}

Status Transport::publish(const Message& message, Time now) {
  if (validate(message, now, limits_)) {
    ++stats_.refused_outgoing;
    return Status::invalid_argument;
  }
  if (segment_length_m_ > 0.0) {
    if (const auto* state = std::get_if<VehicleState>(&message)) {
      const std::int32_t k = segment_of(state->position_m, segment_length_m_);
      if (segment_ != k) {
        if (const Status moved = backend_->move_to_segment(k); moved != Status::ok) return moved;
        segment_ = k;
      }
    }
  }
  const Status s = backend_->write(message);
  if (s == Status::ok) ++stats_.sent[static_cast<std::size_t>(topic_of(message))];
  return s;
}

void Transport::drain(Time now, std::vector<Incoming>& out) {
  scratch_.clear();
  queue_->take(scratch_);
  for (auto& [item, partition] : scratch_) {
    if (auto* message = std::get_if<Message>(&item)) {
      std::optional<Refusal> refusal = validate(*message, now, limits_);
      // A vehicle publishes in the partition of its own id (with security, the only one its permissions allow):
      // a sample in another vehicle's name is refused here. A clock tick has no vehicle sender.
      if (!refusal && partition && topic_of(*message) != Topic::clock_tick) {
        const bool segmented = segment_length_m_ > 0.0 && topic_of(*message) == Topic::vehicle_state;
        const std::string_view expected =
            segmented ? sender_of_segment_partition(*partition) : std::string_view{*partition};
        if (sender_of(*message) != expected) refusal = Refusal::wrong_partition;
      }
      if (refusal) {
        ++stats_.refused[static_cast<std::size_t>(*refusal)];
        continue;
      }
      ++stats_.received[static_cast<std::size_t>(topic_of(*message))];
    } else {
      ++stats_.peer_events;
    }
    out.push_back(std::move(item));
  }
}

}  // namespace row::transport
