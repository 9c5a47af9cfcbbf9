// A peer process for the transport conformance suite. It opens one backend and, by role:
//   state      publishes its VehicleState at --rate Hz until killed (peer-loss tests);
//   responder  publishes state and answers MergeRequests to --id with a rational ResponderEndpoint;
//   requester  publishes state, asks --peer once, and exits 0 when the negotiation ends consented (1 otherwise);
//   pinger     repeats a warm-up request to --peer (a responder) until it is answered, then sends --count requests
//              one after the other and prints the round trip request -> response (min, p50, p90, p99, max in
//              microseconds). docs/transport.md quotes it.
// It stamps with the host's monotonic clock, as the suite does. --vendor-config=FILE gives the backend a vendor XML
// of the caller's own (tests/transport/packet_loss.sh: a veth interface between two network namespaces).
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "row/protocol/requester.hpp"
#include "row/protocol/responder.hpp"
#include "row/transport/transport.hpp"

namespace {

std::string arg(int argc, char** argv, const char* name, const char* fallback) {
  const std::size_t n = std::strlen(name);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], name, n) == 0 && argv[i][n] == '=') return argv[i] + n + 1;
  }
  return fallback;
}

using Clock = std::chrono::steady_clock;

row::Time stamp_now() { return std::chrono::duration_cast<row::Time>(Clock::now().time_since_epoch()); }

/// @brief Repeats one request to `peer` (id 0, which the measured requests never use) every 100 ms until its answer
/// comes or `give_up`. An answer means that the request writer and the response reader on both sides have matched;
/// the responder answers every copy of the same (requester, request id) with its first answer, so the repeats
/// change nothing it decides. @return true when answered.
bool warm_up(row::transport::Transport& t, const std::string& id, const std::string& peer, Clock::time_point give_up) {
  using namespace row;
  using namespace std::chrono;
  MergeRequest r;
  r.request_id = std::numeric_limits<RequestId>::max();  // apart from the pings' 1, 2, ...; 0 is refused (no request)
  r.from = id;
  r.to = peer;
  r.target_lane = 2;
  std::vector<transport::Incoming> in;
  auto last_sent = Clock::now() - seconds{1};
  while (Clock::now() < give_up) {
    if (Clock::now() - last_sent >= milliseconds{100}) {
      last_sent = Clock::now();
      r.sent_at = stamp_now();
      t.publish(r, r.sent_at);
    }
    t.wait_for(milliseconds{50});
    in.clear();
    t.drain(stamp_now(), in);
    for (const auto& item : in) {
      const auto* m = std::get_if<Message>(&item);
      if (const auto* a = m ? std::get_if<MergeResponse>(m) : nullptr; a && a->request_id == r.request_id) return true;
    }
  }
  return false;
}

// Round trips of `count` requests to `peer`, one at a time, after a warm-up request was answered.
int ping(row::transport::Transport& t, const std::string& id, const std::string& peer, int count, double limit_s) {
  using namespace row;
  using namespace std::chrono;
  auto now = stamp_now;
  const auto give_up = Clock::now() + duration_cast<Clock::duration>(duration<double>(limit_s));
  std::vector<transport::Incoming> in;
  if (!warm_up(t, id, peer, give_up)) {
    std::fprintf(stderr, "pinger: %s never answered the warm-up request\n", peer.c_str());
    return 1;
  }
  std::vector<double> rtt_us;
  for (int i = 1; i <= count && Clock::now() < give_up; ++i) {
    MergeRequest r;
    r.request_id = static_cast<RequestId>(i);
    r.from = id;
    r.to = peer;
    r.target_lane = 2;
    r.sent_at = now();
    const auto sent = Clock::now();
    t.publish(r, r.sent_at);
    bool answered = false;
    while (!answered && Clock::now() < give_up) {
      t.wait_for(milliseconds{100});
      in.clear();
      t.drain(now(), in);
      for (const auto& item : in) {
        const auto* m = std::get_if<Message>(&item);
        if (const auto* a = m ? std::get_if<MergeResponse>(m) : nullptr; a && a->request_id == r.request_id) {
          answered = true;
        }
      }
    }
    if (answered) rtt_us.push_back(duration<double, std::micro>(Clock::now() - sent).count());
  }
  if (rtt_us.empty()) return 1;
  std::sort(rtt_us.begin(), rtt_us.end());
  auto q = [&](double p) { return rtt_us[std::min(rtt_us.size() - 1, static_cast<std::size_t>(p * rtt_us.size()))]; };
  std::printf("round trips %zu of %d: min %.0f p50 %.0f p90 %.0f p99 %.0f max %.0f us\n", rtt_us.size(), count,
              rtt_us.front(), q(0.5), q(0.9), q(0.99), rtt_us.back());
  return static_cast<int>(rtt_us.size()) == count ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace row;
  using namespace std::chrono;
  const std::string vendor = arg(argc, argv, "--vendor", "cyclonedds");
  const std::string role = arg(argc, argv, "--role", "state");
  const std::string id = arg(argc, argv, "--id", "probe");
  const std::string peer = arg(argc, argv, "--peer", "suite");
  const int domain = std::atoi(arg(argc, argv, "--domain", "0").c_str());
  const double rate = std::atof(arg(argc, argv, "--rate", "20").c_str());
  const double limit_s = std::atof(arg(argc, argv, "--limit", "30").c_str());
  const int count = std::atoi(arg(argc, argv, "--count", "1000").c_str());

  transport::BackendConfig config;
  config.domain_id = domain;
  config.participant_name = id;
  config.vendor_config_file = arg(argc, argv, "--vendor-config", "");  // empty: the shipped loopback-only default
  auto opened = transport::Transport::open(vendor, config);
  if (auto* e = std::get_if<transport::Error>(&opened)) {
    std::fprintf(stderr, "probe: %s\n", e->message.c_str());
    return 2;
  }
  auto& t = *std::get<std::unique_ptr<transport::Transport>>(opened);
  const auto start = steady_clock::now();
  // Stamps on the host's monotonic clock, the same clock as the suite's (validation compares the two).
  auto now = [] { return duration_cast<Time>(steady_clock::now().time_since_epoch()); };
  auto elapsed_s = [&] { return duration<double>(steady_clock::now() - start).count(); };

  ResponderEndpoint responder(id, std::make_unique<RationalResponder>());
  std::optional<RequesterSession> session;
  Rng rng(1);
  VehicleState self;
  self.id = id;
  self.lane = 2;
  self.target_lane = 2;
  self.speed_mps = 20.0;
  const auto period = duration_cast<nanoseconds>(duration<double>(1.0 / rate));
  std::vector<transport::Incoming> in;
  if (role == "pinger") return ping(t, id, peer, count, limit_s);
  std::printf("ready\n");
  std::fflush(stdout);
  while (elapsed_s() < limit_s) {
    self.stamp = now();
    ++self.seq;
    t.publish(self, now());
    // Ask after a second of discovery; repeat the request every 0.5 s while the session is open (a copy written
    // before the peer's reader matched is lost), with a fresh window each second attempt.
    if (role == "requester" && self.seq > 20 && self.seq % 10 == 0 && (!session || !session->ended())) {
      MergeRequest r;
      r.request_id = 1;
      r.from = id;
      r.to = peer;
      r.target_lane = 2;
      r.sent_at = now();
      if (!session || session->next_deadline() <= now() + seconds{1}) session.emplace(r, seconds{3});
      t.publish(session->request(), now());
    }
    t.wait_for(period);
    in.clear();
    t.drain(now(), in);
    for (const auto& item : in) {
      const auto* m = std::get_if<Message>(&item);
      if (!m) continue;
      if (const auto* request = std::get_if<MergeRequest>(m); request && role == "responder") {
        ResponderContext c;
        c.own_speed_mps = 20.0;
        c.own_lane = c.own_target_lane = request->target_lane;  // a probe stands in the lane asked for
        c.requester_speed_mps = 20.0;
        c.gap_to_requester_m = 50.0;
        if (auto response = responder.on_request(*request, c, now(), rng)) t.publish(*response, now());
      }
      if (const auto* response = std::get_if<MergeResponse>(m); response && session) {
        session->on_response(*response, now());
      }
    }
    if (session && session->ended()) {
      std::printf("negotiation %s\n", to_string(*session->end()));
      return *session->end() == SessionEnd::consented ? 0 : 1;
    }
  }
  return role == "requester" ? 1 : 0;
}
