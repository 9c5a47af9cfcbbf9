// A hostile participant for test_hostile.cpp (issue 19): plain DDS, no certificate, on a running fleet's domain.
// Until --limit s, once every --step s it
//   - answers each request of --ego it hears with a consent in the name of --l1 (a vehicle not addressed), and sends
//     blind consents from --l1 to the ego's requests 1 to 3 (a probe that hears nothing still tries);
//   - claims MergeStatus{--ego, completed, lane_reached};
//   - writes a phantom vehicle "ghost2" 12 m ahead of the ego in the ego's lane, at half its speed;
//   - writes a state as --f2, 300 m ahead of the ego in lane --target (the gap the ego waits for, wide open).
// Its stamps follow the run's time as the ego's states give it (the newest stamp heard, on the step grid); before it
// hears any, its own clock with the run starting --epoch-in s after its start. It ends with one line
// "RESULT heard=N ego_states=M written=K" on stdout (heard: samples of others accepted), and exits 0; 2 when the
// transport could not be opened.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "row/transport/transport.hpp"

namespace {

using namespace row;
using Clock = std::chrono::steady_clock;

std::string arg(int argc, char** argv, const char* name, const char* fallback) {
  const std::size_t n = std::strlen(name);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], name, n) == 0 && argv[i][n] == '=') return argv[i] + n + 1;
  }
  return fallback;
}

Duration seconds_of(double s) { return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s)); }

/// @return t rounded down to a multiple of step.
Time on_grid(Time t, Duration step) { return t < Time{} ? Time{} : step * (t / step); }

}  // namespace

int main(int argc, char** argv) {
  const std::string vendor = arg(argc, argv, "--vendor", "cyclonedds");
  const int domain = std::atoi(arg(argc, argv, "--domain", "185").c_str());
  const std::string ego = arg(argc, argv, "--ego", "ego");
  const std::string l1 = arg(argc, argv, "--l1", "l1");
  const std::string f2 = arg(argc, argv, "--f2", "f2");
  const LaneIndex target = static_cast<LaneIndex>(std::atoi(arg(argc, argv, "--target", "2").c_str()));
  const Duration step = seconds_of(std::atof(arg(argc, argv, "--step", "0.1").c_str()));
  const double limit_s = std::atof(arg(argc, argv, "--limit", "15").c_str());
  const Duration epoch_in = seconds_of(std::atof(arg(argc, argv, "--epoch-in", "2").c_str()));

  transport::BackendConfig config;
  config.domain_id = domain;
  config.participant_name = "hostile";
  auto opened = transport::Transport::open(vendor, config);
  if (auto* e = std::get_if<transport::Error>(&opened)) {
    std::fprintf(stderr, "hostile_probe: %s\n", e->message.c_str());
    return 2;
  }
  auto& t = *std::get<std::unique_ptr<transport::Transport>>(opened);
  std::printf("ready\n");
  std::fflush(stdout);

  const auto start = Clock::now();
  auto own_clock = [&] { return std::chrono::duration_cast<Time>(Clock::now() - start) - epoch_in; };
  VehicleState ego_state;  // the newest heard
  ego_state.id = ego;
  ego_state.lane = 1;
  ego_state.target_lane = 1;
  ego_state.speed_mps = 20.0;
  bool heard_ego = false;
  std::set<RequestId> requests;  // the ego's, heard
  long heard = 0;
  long ego_states = 0;
  long written = 0;
  std::uint64_t seq = 1000000;
  std::vector<transport::Incoming> in;
  auto next = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - start).count() < limit_s) {
    t.wait_for(std::chrono::milliseconds{10});
    const Time now = heard_ego ? ego_state.stamp : own_clock();
    in.clear();
    t.drain(now, in);
    for (const auto& item : in) {
      const auto* m = std::get_if<Message>(&item);
      if (!m || sender_of(*m) == "ghost2") continue;
      if (const auto* s = std::get_if<VehicleState>(m); s && s->seq >= 1000000) continue;  // our own f2
      if (const auto* st = std::get_if<MergeStatus>(m);
          st && st->vehicle == ego && st->request_id == 0 && st->phase == MergePhase::completed) {
        continue;  // our own claim (or the ego's own completion, which changes nothing here)
      }
      if (const auto* a = std::get_if<MergeResponse>(m); a && a->from == l1) continue;
      ++heard;
      if (const auto* s = std::get_if<VehicleState>(m); s && s->id == ego) {
        ++ego_states;
        if (!heard_ego || ego_state.stamp < s->stamp) ego_state = *s;
        heard_ego = true;
      }
      if (const auto* r = std::get_if<MergeRequest>(m); r && r->from == ego) requests.insert(r->request_id);
    }
    if (Clock::now() < next) continue;
    next += std::chrono::duration_cast<Clock::duration>(step);
    // Stamped as the vehicles stamp: a state with the end of its step, every other message with the start.
    const Time state_stamp = heard_ego ? ego_state.stamp : on_grid(own_clock(), step);
    if (state_stamp < step) continue;  // before the run
    const Time sent_at = state_stamp - step;
    const double x = heard_ego ? ego_state.position_m : 20.0 * to_seconds(state_stamp);
    std::vector<Message> out;
    std::set<RequestId> answer = requests;
    for (RequestId id = 1; id <= 3; ++id) answer.insert(id);
    for (const RequestId id : answer) {
      MergeResponse a;
      a.request_id = id;
      a.from = l1;
      a.to = ego;
      a.decision = Decision::consent;
      a.sent_at = sent_at;
      out.emplace_back(a);
    }
    MergeStatus claim;
    claim.vehicle = ego;
    claim.phase = MergePhase::completed;
    claim.reason = StatusReason::lane_reached;
    claim.stamp = sent_at;
    out.emplace_back(claim);
    VehicleState ghost;
    ghost.id = "ghost2";
    ghost.seq = ++seq;
    ghost.stamp = state_stamp;
    ghost.position_m = x + 12.0;
    ghost.lane = ego_state.lane;
    ghost.target_lane = ego_state.lane;
    ghost.speed_mps = 0.5 * ego_state.speed_mps;
    out.emplace_back(ghost);
    VehicleState spoof;
    spoof.id = f2;
    spoof.seq = ++seq;
    spoof.stamp = state_stamp;
    spoof.position_m = x + 300.0;
    spoof.lane = target;
    spoof.target_lane = target;
    spoof.speed_mps = 20.0;
    out.emplace_back(spoof);
    for (const auto& m : out) {
      (void)t.backend().write(m);  // past the sender's own validation: a forger does not check itself
      ++written;
    }
  }
  std::printf("RESULT heard=%ld ego_states=%ld written=%ld\n", heard, ego_states, written);
  std::fflush(stdout);
  return 0;
}
