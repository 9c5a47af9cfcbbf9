#include "bench/latency.hpp"

#include <algorithm>
#include <optional>
#include <thread>
#include <utility>

#include "bench/monotonic.hpp"
#include "bench/raw_pingpong.hpp"
#include "row/model/params.hpp"
#include "row/protocol/requester.hpp"
#include "row/transport/transport.hpp"

namespace row::bench {
namespace {

using std::chrono::duration;
using std::chrono::duration_cast;
using std::chrono::milliseconds;
using std::chrono::seconds;

/// How long the responder may take to be heard, and a raw echo to be matched.
constexpr seconds discovery_bound{30};
/// One round trip of either kind that takes longer is counted unanswered (the protocol's feedback window).
constexpr seconds reply_bound{3};

/// V_ego: a Transport, its own state at 20 Hz, and one RequesterSession at a time.
class Ego {
 public:
  explicit Ego(transport::Transport& t) : t_(t) {
    self_.id = raw_requester_id;
    self_.lane = 1;
    self_.target_lane = 2;
    self_.position_m = 0.0;
    self_.speed_mps = 20.0;
  }

  /// Publishes the state when its 20 Hz step is due, as a vehicle does between two negotiations.
  void publish_state_if_due() {
    const Time now = monotonic_now();
    if (now < next_state_) return;
    ++self_.seq;
    self_.stamp = now;
    t_.publish(self_, now);
    next_state_ = now + milliseconds{50};
  }

  /// @return true once the responder's state has been received (its readers have matched by then too).
  bool heard_responder(Time until, const std::atomic<bool>& stop) {
    while (monotonic_now() < until && !stop.load()) {
      publish_state_if_due();
      t_.wait_for(milliseconds{50});
      in_.clear();
      t_.drain(monotonic_now(), in_);
      for (const auto& item : in_) {
        if (const auto* m = std::get_if<Message>(&item); m && sender_of(*m) == raw_responder_id) return true;
      }
    }
    return false;
  }

  /// @brief One negotiation: the request through the Transport, the response through validation into the session.
  /// @return the round trip and its request leg (to the responder's stamp) in microseconds, or nullopt when the
  ///         feedback window closed without a response.
  std::optional<std::pair<double, double>> negotiate(RequestId id) {
    MergeRequest r;
    r.request_id = id;
    r.from = raw_requester_id;
    r.to = raw_responder_id;
    r.target_lane = 2;
    r.gap_m = 50.0;
    const Time start = monotonic_now();
    r.sent_at = start;
    RequesterSession session(r, Params{}.feedback_window);
    t_.publish(session.request(), start);
    while (!session.ended()) {
      const Time now = monotonic_now();
      const Time deadline = std::min<Time>(*session.next_deadline(), start + reply_bound);
      if (now >= deadline) return std::nullopt;
      t_.wait_for(deadline - now);
      in_.clear();
      t_.drain(monotonic_now(), in_);
      for (const auto& item : in_) {
        const auto* m = std::get_if<Message>(&item);
        if (const auto* a = m ? std::get_if<MergeResponse>(m) : nullptr) session.on_response(*a, monotonic_now());
      }
    }
    const double total = duration<double, std::micro>(monotonic_now() - start).count();
    return std::make_pair(total, duration<double, std::micro>(session.response()->sent_at - start).count());
  }

 private:
  transport::Transport& t_;
  VehicleState self_;
  Time next_state_{};
  std::vector<transport::Incoming> in_;
};

/// @return the raw round trip and its request leg in microseconds, or nullopt without echo within reply_bound.
std::optional<std::pair<double, double>> raw_round_trip(RawPinger& pinger, std::uint64_t id) {
  const Time start = monotonic_now();
  const auto echoed = pinger.ping(id, reply_bound);
  if (!echoed) return std::nullopt;
  const double total = duration<double, std::micro>(monotonic_now() - start).count();
  return std::make_pair(total, duration<double, std::micro>(Time{*echoed} - start).count());
}

/// @return "" when every peer started, otherwise why not.
std::string start_peers(const LatencyOptions& o, Launcher& launcher) {
  const std::string common = "--vendor=" + o.vendor;
  const std::string limit = "--limit=" + std::to_string(o.limit_s + 30.0);
  std::string error;
  for (int i = 0; i < o.background; ++i) {
    const std::string id = "bg" + std::to_string(i);
    if (!launcher.start_peer(id,
                             {"--role=state", common, "--domain=" + std::to_string(o.domain), "--id=" + id,
                              "--position=" + std::to_string(30.0 * (i + 2)), limit},
                             error)) {
      return error;
    }
  }
  if (!launcher.start_peer(raw_responder_id,
                           {"--role=responder", common, "--domain=" + std::to_string(o.domain),
                            std::string{"--id="} + raw_responder_id, "--position=-40", "--lane=2", limit},
                           error)) {
    return error;
  }
  if (!launcher.start_peer(
          "echo", {"--role=echo", common, "--domain=" + std::to_string(o.domain + 1), "--id=echo", limit}, error)) {
    return error;
  }
  return {};
}

}  // namespace

void RoundTrips::add(double total, double request_leg) {
  total_us.push_back(total);
  request_leg_us.push_back(request_leg);
  response_leg_us.push_back(total - request_leg);
}

void RoundTrips::sort() {
  std::sort(total_us.begin(), total_us.end());
  std::sort(request_leg_us.begin(), request_leg_us.end());
  std::sort(response_leg_us.begin(), response_leg_us.end());
}

std::variant<LatencyResult, std::string> run_latency(const LatencyOptions& o, Launcher& launcher,
                                                     const std::atomic<bool>& stop) {
  if (o.samples <= 0 || o.background < 0) return std::string{"--samples must be positive, --background >= 0"};
  const Time end = monotonic_now() + duration_cast<Duration>(duration<double>(o.limit_s));
  transport::BackendConfig config;
  config.domain_id = o.domain;
  config.participant_name = raw_requester_id;
  auto opened = transport::Transport::open(o.vendor, config);
  if (auto* e = std::get_if<transport::Error>(&opened)) return e->message;
  auto& t = *std::get<std::unique_ptr<transport::Transport>>(opened);
  std::string error;
  auto pinger = make_raw_pinger(o.vendor, o.domain + 1, error);
  if (!pinger) return error;
  if (auto why = start_peers(o, launcher); !why.empty()) return why;

  Ego ego(t);
  const Time discovered_by = std::min(end, monotonic_now() + discovery_bound);
  if (!ego.heard_responder(discovered_by, stop)) return std::string{"the responder was never heard"};
  // From here V_ego wakes only for a response addressed to it, as V_f2 only for a request addressed to it (peer.cpp);
  // the background states are drained with the next response or at the next state step.
  t.set_wake_filter(transport::wake_on_negotiation_for(raw_requester_id));
  // Warm-up, not measured: the first raw echo (its endpoints have matched) and one answered negotiation.
  std::uint64_t raw_id = 1;
  while (!pinger->ping(raw_id++, seconds{1})) {
    if (monotonic_now() > discovered_by || stop.load()) return std::string{"the raw echo never answered"};
    std::this_thread::sleep_for(milliseconds{10});  // a write that failed at once: do not spin
  }
  RequestId negotiation_id = 1;
  while (!ego.negotiate(negotiation_id++)) {
    if (monotonic_now() > discovered_by || stop.load()) return std::string{"the responder never answered"};
  }

  LatencyResult r;
  r.vendor = o.vendor;
  r.background = o.background;
  for (int i = 0; i < o.samples && !stop.load() && monotonic_now() < end; ++i) {
    ego.publish_state_if_due();
    if (auto us = raw_round_trip(*pinger, raw_id++))
      r.raw.add(us->first, us->second);
    else
      ++r.raw_unanswered;
    ego.publish_state_if_due();
    if (auto us = ego.negotiate(negotiation_id++)) {
      r.negotiation.add(us->first, us->second);
    } else {
      ++r.negotiation_unanswered;
    }
    if (const auto gone = launcher.exited(); !gone.empty()) return "peer " + gone.front() + " during the run";
  }
  r.raw.sort();
  r.negotiation.sort();
  if (r.raw.total_us.empty() || r.negotiation.total_us.empty()) return std::string{"no round trip was answered"};
  return r;
}

}  // namespace row::bench
