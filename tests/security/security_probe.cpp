// A participant for the DDS Security tests (test_security.cpp) and for the round-trip cost of security
// (docs/security.md). One Transport, secure or not, and a role:
//   talker     publishes its VehicleState and a MergeRequest to --to (a marker id no certificate carries) as
//              vehicle --as (default: --id), every 1/--rate s;
//   listener   counts what it receives;
//   requester  asks --peer once a second (a fresh RequesterSession each time) and records how the core handled
//              each response (ResponseHandling);
//   liar       answers every request addressed to --answer-for with a consent sent as vehicle --as;
//   responder  answers the requests addressed to it (rational responder), as transport_probe does;
//   pinger     repeats a warm-up request to --peer until it is answered, then sends --count requests one after the
//              other and prints the round trips.
// When a role ends: without --until or --until-file, after a window of --limit s. With them, once every count of
// --until=KEY:N[,KEY:N...] reached N (KEY: a key of the RESULT line, e.g. from_car1, wrong_partition,
// handling_wrong_sender; the line "REACHED" is printed then) and the file --until-file=PATH exists; --limit is then a
// hang bound, and running out of it is exit 3. So a test ends its probes on what they saw, not on a clock that
// started before discovery and the secure handshakes: a listener on N samples, a talker once the test made PATH.
// Security: --secure=DIR uses the files `row security init DIR` made for identity --identity (default --id) and
// publishes in the partition of that identity (--partition overrides it; --partitioned turns partitions on without
// security). Every role but the pinger ends with one line "RESULT key=value ..." on stdout, and the process exits 0;
// 2 means the transport could not be opened (its message on stderr), 3 that --limit ran out before the --until
// conditions held, 4 a malformed --until. A secure Fast DDS listener that heard nothing for 15 s starts over with a
// new participant (RESULT's rejoins), as a secure Fast DDS vehicle does (docs/security.md, "Known issue").
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "row/protocol/requester.hpp"
#include "row/protocol/responder.hpp"
#include "row/transport/transport.hpp"

namespace {

using namespace row;
using Clock = std::chrono::steady_clock;

std::string arg(int argc, char** argv, const char* name, const char* fallback) {
  const std::size_t n = std::strlen(name);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], name, n) == 0 && argv[i][n] == '=') return argv[i] + n + 1;
    if (std::strcmp(argv[i], name) == 0) return "1";
  }
  return fallback;
}

/// Stamps on the host's monotonic clock, the same in every probe (validation compares them).
Time now() { return std::chrono::duration_cast<Time>(Clock::now().time_since_epoch()); }

struct Counts {
  std::map<std::string, int> accepted_from;  // sender -> messages accepted by the transport
  int accepted = 0;
  int requests_to_marker = 0;
  std::map<std::string, int> handling;  // requester: ResponseHandling -> count
  int rejoins = 0;                      // new participants after hearing nothing (secure Fast DDS listener)
};

/// The key=value pairs of the RESULT line, in the order printed.
std::vector<std::pair<std::string, long long>> result_values(const Counts& c, const transport::TransportStats& stats) {
  std::vector<std::pair<std::string, long long>> values{
      {"accepted", c.accepted},
      {"refused", static_cast<long long>(stats.refused_total())},
      {"wrong_partition", static_cast<long long>(stats.refused[static_cast<std::size_t>(Refusal::wrong_partition)])},
      {"to_marker", c.requests_to_marker},
      {"rejoins", c.rejoins}};
  for (const auto& [sender, n] : c.accepted_from) values.emplace_back("from_" + sender, n);
  for (const auto& [h, n] : c.handling) values.emplace_back("handling_" + h, n);
  return values;
}

void print_result(const Counts& c, const transport::TransportStats& stats) {
  std::printf("RESULT");
  for (const auto& [key, n] : result_values(c, stats)) std::printf(" %s=%lld", key.c_str(), n);
  std::printf("\n");
  std::fflush(stdout);
}

/// What ends a role before --limit (see the top of the file): every count reached, and the file there.
struct Until {
  std::vector<std::pair<std::string, long long>> counts;  // RESULT key -> at least this many
  std::string file;
  bool any() const { return !counts.empty() || !file.empty(); }
};

/// Parses --until's "KEY:N[,KEY:N...]" into `until`. @return false when an item is not KEY:N with N > 0.
bool parse_counts(const std::string& text, Until& until) {
  std::size_t at = 0;
  while (at < text.size()) {
    const auto comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    const auto colon = item.rfind(':');
    if (colon == std::string::npos || colon == 0) return false;
    char* end = nullptr;
    const long long n = std::strtoll(item.c_str() + colon + 1, &end, 10);
    if (end == item.c_str() + colon + 1 || *end != '\0' || n <= 0) return false;
    until.counts.emplace_back(item.substr(0, colon), n);
    at = comma + 1;
  }
  return true;
}

/// @return true when every count of `until` is reached in `values` (a key not there counts 0).
bool counts_reached(const Until& until, const std::vector<std::pair<std::string, long long>>& values) {
  for (const auto& [key, wanted] : until.counts) {
    const auto found = std::find_if(values.begin(), values.end(), [&](const auto& v) { return v.first == key; });
    if (found == values.end() || found->second < wanted) return false;
  }
  return true;
}

/// @brief Repeats one request to `peer` (id 0, which the measured requests never use) every 100 ms until its answer
/// comes or `give_up`. An answer means that the request writer and the response reader on both sides have matched
/// (secure matching takes longer, and by how much depends on the load); the responder answers every copy of the same
/// (requester, request id) with its first answer, so the repeats change nothing it decides.
/// @return true when answered.
bool warm_up(transport::Transport& t, const std::string& id, const std::string& peer, Clock::time_point give_up) {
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
      r.sent_at = now();
      t.publish(r, r.sent_at);
    }
    t.wait_for(milliseconds{50});
    in.clear();
    t.drain(now(), in);
    for (const auto& item : in) {
      const auto* m = std::get_if<Message>(&item);
      if (const auto* a = m ? std::get_if<MergeResponse>(m) : nullptr; a && a->request_id == r.request_id) return true;
    }
  }
  return false;
}

int ping(transport::Transport& t, const std::string& id, const std::string& peer, int count, double limit_s) {
  using namespace std::chrono;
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
  auto q = [&](double p) {
    const auto n = static_cast<double>(rtt_us.size());
    return rtt_us[std::min(rtt_us.size() - 1, static_cast<std::size_t>(p * n))];
  };
  std::printf("round trips %zu of %d: min %.0f p50 %.0f p90 %.0f p99 %.0f max %.0f us\n", rtt_us.size(), count,
              rtt_us.front(), q(0.5), q(0.9), q(0.99), rtt_us.back());
  return static_cast<int>(rtt_us.size()) == count ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace std::chrono;
  const std::string vendor = arg(argc, argv, "--vendor", "cyclonedds");
  const std::string role = arg(argc, argv, "--role", "listener");
  const std::string id = arg(argc, argv, "--id", "probe");
  const std::string as = arg(argc, argv, "--as", id.c_str());
  const std::string identity = arg(argc, argv, "--identity", id.c_str());
  const std::string secure = arg(argc, argv, "--secure", "");
  const std::string peer = arg(argc, argv, "--peer", "");
  const std::string to = arg(argc, argv, "--to", "zzMarker");
  const std::string answer_for = arg(argc, argv, "--answer-for", "");
  const int domain = std::atoi(arg(argc, argv, "--domain", "120").c_str());
  const double rate = std::atof(arg(argc, argv, "--rate", "20").c_str());
  const double limit_s = std::atof(arg(argc, argv, "--limit", "10").c_str());
  const int count = std::atoi(arg(argc, argv, "--count", "1000").c_str());
  Until until;
  until.file = arg(argc, argv, "--until-file", "");
  if (!parse_counts(arg(argc, argv, "--until", ""), until)) {
    std::fprintf(stderr, "security_probe: --until wants KEY:N[,KEY:N...] with N > 0\n");
    return 4;
  }

  transport::BackendConfig config;
  config.domain_id = domain;
  config.participant_name = id;
  if (!secure.empty()) {
    const std::filesystem::path d{secure};
    config.security.identity_ca = (d / "ca_cert.pem").string();
    config.security.permissions_ca = (d / "ca_cert.pem").string();
    config.security.governance = (d / "governance.p7s").string();
    config.security.identity_certificate = (d / identity / "cert.pem").string();
    config.security.private_key = (d / identity / "key.pem").string();
    config.security.permissions = (d / identity / "permissions.p7s").string();
    config.partition = identity;
  } else if (arg(argc, argv, "--partitioned", "") == "1") {
    config.partition = identity;
  }
  config.partition = arg(argc, argv, "--partition", config.partition.c_str());

  auto open = [&]() -> std::unique_ptr<transport::Transport> {
    auto opened = transport::Transport::open(vendor, config);
    if (auto* e = std::get_if<transport::Error>(&opened)) {
      std::fprintf(stderr, "security_probe: %s\n", e->message.c_str());
      return nullptr;
    }
    return std::move(std::get<std::unique_ptr<transport::Transport>>(opened));
  };
  std::unique_ptr<transport::Transport> transport = open();
  if (!transport) return 2;
  if (role == "pinger") return ping(*transport, id, peer, count, limit_s);
  std::printf("ready\n");
  std::fflush(stdout);

  ResponderEndpoint responder(id, std::make_unique<RationalResponder>());
  std::optional<RequesterSession> session;
  Rng rng(1);
  Counts counts;
  VehicleState self;
  self.id = as;
  self.lane = 2;
  self.target_lane = 2;
  self.speed_mps = 20.0;
  RequestId next_request = 1;
  const auto start = Clock::now();
  const auto period = duration_cast<nanoseconds>(duration<double>(1.0 / rate));
  auto last_ask = start - seconds{10};
  std::vector<transport::Incoming> in;
  // A secure Fast DDS participant whose handshake never completes hears nothing for ever (docs/security.md, "Known
  // issue"); a listener that heard nothing starts over with a new participant after fleet's restart period, as a
  // secure Fast DDS vehicle does before its run starts. The RESULT line counts it (rejoins).
  const bool may_rejoin = !secure.empty() && vendor == "fastdds" && role == "listener";
  constexpr auto rejoin_after = seconds{15};
  auto opened_at = start;
  int rejoins = 0;
  bool reached = false;  // every count of --until
  bool ended = false;    // every --until condition, before --limit
  while (!ended && duration<double>(Clock::now() - start).count() < limit_s) {
    if (may_rejoin && counts.accepted == 0 && Clock::now() - opened_at >= rejoin_after) {
      std::fprintf(stderr, "security_probe: %s heard nothing in %lld s: starting over with a new participant\n",
                   id.c_str(), static_cast<long long>(rejoin_after.count()));
      transport.reset();
      if (!(transport = open())) return 2;
      opened_at = Clock::now();
      ++rejoins;
    }
    auto& t = *transport;
    self.stamp = now();
    ++self.seq;
    // publish() validates as a receiver would; the sender names are the caller's business (that is the test).
    if (role != "listener") t.publish(self, now());
    if (role == "talker") {
      MergeRequest r;
      r.request_id = next_request++;
      r.from = as;
      r.to = to;
      r.target_lane = 2;
      r.sent_at = now();
      t.publish(r, now());
    }
    if (role == "requester" && Clock::now() - last_ask >= seconds{1}) {
      last_ask = Clock::now();
      MergeRequest r;
      r.request_id = next_request++;
      r.from = id;
      r.to = peer;
      r.target_lane = 2;
      r.sent_at = now();
      session.emplace(r, seconds{3});
      t.publish(r, now());
    }
    t.wait_for(period);
    in.clear();
    t.drain(now(), in);
    for (const auto& item : in) {
      const auto* m = std::get_if<Message>(&item);
      if (!m) continue;
      ++counts.accepted;
      ++counts.accepted_from[sender_of(*m)];
      const auto* request = std::get_if<MergeRequest>(m);
      if (request && request->to == to) ++counts.requests_to_marker;
      if (request && role == "responder" && request->to == id) {
        ResponderContext c;
        c.own_speed_mps = 20.0;
        c.own_lane = c.own_target_lane = request->target_lane;  // a probe stands in the lane asked for
        c.requester_speed_mps = 20.0;
        c.gap_to_requester_m = 50.0;
        if (auto response = responder.on_request(*request, c, now(), rng)) t.publish(*response, now());
      }
      if (request && role == "liar" && request->to == answer_for) {
        MergeResponse lie;
        lie.request_id = request->request_id;
        lie.from = as;
        lie.to = request->from;
        lie.decision = Decision::consent;
        lie.sent_at = now();
        t.publish(lie, now());
      }
      if (const auto* response = std::get_if<MergeResponse>(m); response && session && role == "requester") {
        ++counts.handling[to_string(session->on_response(*response, now()))];
      }
    }
    if (!until.any()) continue;
    if (!reached && counts_reached(until, result_values(counts, t.stats()))) {
      reached = true;
      if (!until.counts.empty()) {
        std::printf("REACHED\n");
        std::fflush(stdout);
      }
    }
    ended = reached && (until.file.empty() || std::filesystem::exists(until.file));
  }
  counts.rejoins = rejoins;
  print_result(counts, transport->stats());
  return until.any() && !ended ? 3 : 0;
}
