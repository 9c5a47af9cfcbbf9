#include "bench/peer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "bench/monotonic.hpp"
#include "bench/peer_report.hpp"
#include "bench/raw_pingpong.hpp"
#include "row/protocol/responder.hpp"
#include "row/transport/transport.hpp"

namespace row::bench {
namespace {

using std::chrono::duration;
using std::chrono::duration_cast;
using std::chrono::milliseconds;

/// @return true when `report` was written to `path` (whole: through a temporary file and a rename).
bool write_report(const std::string& path, const PeerReport& report) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << to_json(report) << '\n';
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

/// The vehicle's view of the others: the newest state of each, by id.
class Neighbours {
 public:
  explicit Neighbours(std::int64_t expected) : expected_(expected) {}
  void heard(const VehicleState& s, Time now) {
    auto [it, fresh] = newest_.try_emplace(s.id, s);
    if (!fresh && s.stamp > it->second.stamp) it->second = s;
    if (!all_heard_ && static_cast<std::int64_t>(newest_.size()) >= expected_) all_heard_ = now;
  }
  /// Adds, once every neighbour was heard, the age of each neighbour's newest state at `now`.
  void sample_ages(Time now, Histogram& ages) const {
    if (!all_heard_) return;
    for (const auto& [id, s] : newest_) ages.add(duration_cast<std::chrono::microseconds>(now - s.stamp).count());
  }
  const VehicleState* find(const VehicleId& id) const {
    const auto it = newest_.find(id);
    return it == newest_.end() ? nullptr : &it->second;
  }
  std::int64_t size() const noexcept { return static_cast<std::int64_t>(newest_.size()); }
  std::optional<Time> all_heard() const noexcept { return all_heard_; }

 private:
  std::int64_t expected_;
  std::map<VehicleId, VehicleState> newest_;
  std::optional<Time> all_heard_;
};

/// @return the response of `responder` to `request`, judged with what this vehicle knows of the requester.
std::optional<MergeResponse> answer(ResponderEndpoint& responder, const MergeRequest& request, const VehicleState& self,
                                    const Neighbours& neighbours, Time now, Rng& rng) {
  ResponderContext c;
  c.own_speed_mps = self.speed_mps;
  c.own_lane = self.lane;
  c.own_target_lane = self.target_lane;
  c.gap_to_requester_m = request.gap_m;
  if (const VehicleState* ego = neighbours.find(request.from)) {
    c.requester_speed_mps = ego->speed_mps;
    c.requester_lane = ego->lane;
    c.gap_to_requester_m = std::abs(ego->position_m - self.position_m);
  }
  return responder.on_request(request, c, now, rng);
}

/// The `state` and `responder` roles.
int run_vehicle(const PeerOptions& o, const std::atomic<bool>& stop) {
  transport::BackendConfig config;
  config.domain_id = o.domain;
  config.participant_name = o.id;
  config.segment_length_m = o.segment_length_m;
  config.best_effort_state = true;  // a real-time vehicle, as `row vehicle` of a real-time scenario
  auto opened = transport::Transport::open(o.vendor, config);
  if (auto* e = std::get_if<transport::Error>(&opened)) {
    std::fprintf(stderr, "row bench peer %s: %s\n", o.id.c_str(), e->message.c_str());
    return 2;
  }
  auto& t = *std::get<std::unique_ptr<transport::Transport>>(opened);
  const bool responds = o.role == "responder";
  // Woken only for what it must answer at once (a responder: a request addressed to it); everything else is drained
  // at its 20 Hz step, as `row vehicle` in real time does, instead of a wake-up per received sample.
  t.set_wake_filter(responds ? transport::wake_on_negotiation_for(o.id)
                             : transport::IncomingQueue::WakeFilter{[](const transport::Incoming&) { return false; }});
  ResponderEndpoint responder(o.id, std::make_unique<RationalResponder>());
  Rng rng(1);
  Neighbours neighbours(o.neighbours);
  PeerReport report;
  report.id = o.id;

  VehicleState self;
  self.id = o.id;
  self.lane = o.lane;
  self.target_lane = o.lane;
  self.position_m = o.position_m;
  self.speed_mps = 20.0;
  const auto period = duration_cast<Duration>(duration<double>(1.0 / std::max(0.1, o.rate_hz)));
  const Time end = monotonic_now() + duration_cast<Duration>(duration<double>(o.limit_s));
  Time next_step = monotonic_now();
  bool announced = false;
  std::vector<transport::Incoming> in;
  while (!stop.load() && monotonic_now() < end) {
    const Time before = monotonic_now();
    if (next_step > before) t.wait_for(std::min<Duration>(next_step - before, milliseconds{100}));
    const Time now = monotonic_now();
    in.clear();
    t.drain(now, in);
    for (const auto& item : in) {
      const auto* m = std::get_if<Message>(&item);
      if (m == nullptr) continue;
      if (const auto* s = std::get_if<VehicleState>(m)) {
        neighbours.heard(*s, now);
      } else if (const auto* r = std::get_if<MergeRequest>(m); r && responds) {
        if (auto response = answer(responder, *r, self, neighbours, now, rng)) {
          response->sent_at = monotonic_now();
          t.publish(*response, response->sent_at);
        }
      }
    }
    if (!announced && neighbours.all_heard() && !o.report_path.empty()) {
      announced = true;
      std::ofstream(o.report_path + ".heard") << neighbours.all_heard()->count() << '\n';  // scale.cpp polls for it
    }
    if (now < next_step) continue;
    neighbours.sample_ages(now, report.ages);
    ++self.seq;
    self.stamp = monotonic_now();
    t.publish(self, self.stamp);
    next_step += period;
    if (next_step < now) next_step = now + period;  // fell behind (a loaded host): no burst to catch up
  }
  report.neighbours_heard = neighbours.size();
  if (const auto at = neighbours.all_heard()) report.all_heard_ns = at->count();
  report.refused = t.stats().refused_total();
  if (!o.report_path.empty() && !write_report(o.report_path, report)) {
    std::fprintf(stderr, "row bench peer %s: cannot write %s\n", o.id.c_str(), o.report_path.c_str());
    return 2;
  }
  return 0;
}

/// The `echo` role: the raw ping-pong's answering end, until stopped.
int run_echo(const PeerOptions& o, const std::atomic<bool>& stop) {
  std::string error;
  auto echo = make_raw_echo(o.vendor, o.domain, error);
  if (!echo) {
    std::fprintf(stderr, "row bench peer %s: %s\n", o.id.c_str(), error.c_str());
    return 2;
  }
  const Time end = monotonic_now() + duration_cast<Duration>(duration<double>(o.limit_s));
  while (!stop.load() && monotonic_now() < end) std::this_thread::sleep_for(milliseconds{50});
  return 0;
}

}  // namespace

int run_peer(const PeerOptions& options, const std::atomic<bool>& stop) {
  if (options.role == "echo") return run_echo(options, stop);
  if (options.role == "state" || options.role == "responder") return run_vehicle(options, stop);
  std::fprintf(stderr, "row bench peer: unknown role '%s' (state, responder, echo)\n", options.role.c_str());
  return 2;
}

}  // namespace row::bench
