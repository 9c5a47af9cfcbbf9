#include "row/sim/failure_trial.hpp"

namespace row::sim {
namespace {

// The fault's own stream: Rng(seed) would repeat the traffic's seeds (merge_trial_vehicles draws them from
// mt19937_64(seed)), so the seed is mixed with a constant first.
constexpr std::uint64_t fault_stream = 0x7AB1E2FA11u;

std::uint64_t mix(std::uint64_t z) noexcept {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

double between(Rng& rng, double lo, double hi) noexcept { return lo + (hi - lo) * rng.uniform(); }

// Beyond the cap, a move already under way is still followed to its outcome, for at most this long.
constexpr Duration outcome_grace = std::chrono::seconds{30};

}  // namespace

const char* to_string(FailureState s) noexcept {
  switch (s) {
    case FailureState::completed: return "completed";
    case FailureState::returned: return "returned";
    case FailureState::collision: return "collision";
    case FailureState::no_merge: break;
  }
  return "no_merge";
}

void draw_failure(FailureTrialSetup& s, std::uint64_t seed, const FailureRanges& r) {
  Rng rng(mix(seed ^ fault_stream));
  s.f2_speed_mps = between(rng, r.f2_speed_min_mps, r.f2_speed_max_mps);
  s.accel_start_s = between(rng, r.accel_start_min_s, r.accel_start_max_s);
  s.accel_mps2 = between(rng, r.accel_min_mps2, r.accel_max_mps2);
}

MergeTrialSetup merge_setup_of(const FailureTrialSetup& s) {
  MergeTrialSetup m;
  m.params = s.params;
  m.strategy = s.strategy;
  m.flow_veh_h = s.flow_veh_h;
  m.responder = s.responder;
  m.consent_probability = s.consent_probability;
  m.ego_speed_mps = s.ego_speed_mps;
  m.lane_speed_mps = s.f2_speed_mps;
  m.step = s.step;
  m.time_cap = s.time_cap;
  m.channel_faults = s.channel_faults;
  return m;
}

std::vector<SeededVehicle> failure_trial_vehicles(const FailureTrialSetup& s, std::uint64_t seed) {
  std::vector<SeededVehicle> vehicles = merge_trial_vehicles(merge_setup_of(s), seed);
  FaultSetup fault;
  fault.kind = FaultKind::accelerate_after_consent;
  fault.start_after = from_seconds(s.accel_start_s);
  fault.accel_mps2 = s.accel_mps2;
  fault.up_to_speed_mps = s.up_to_speed_mps;
  for (auto& v : vehicles) {
    if (v.setup.role == Role::driving) v.setup.fault = fault;
  }
  return vehicles;
}

FailureTrialResult run_failure_trial(const FailureTrialSetup& s, std::uint64_t seed) {
  const MergeTrialSetup m = merge_setup_of(s);
  World world = make_merge_world(m, failure_trial_vehicles(s, seed));
  FailureTrialResult r;
  r.vehicles = world.hosts().size();
  const LaneChangeStrategy& ego = *world.hosts().front().vehicle().strategy();
  Referee referee(s.params);
  std::vector<VehicleState> states;                                         // every step's, in one buffer
  world.on_sent = [&](const Message& msg, Time) { referee.observe(msg); };  // states: judged below
  for (;;) {
    const bool moving = ego.stats().started_at.has_value();
    if (world.now() >= s.time_cap + (moving ? outcome_grace : Duration{})) break;
    world.step();
    ++r.steps;
    world.states(states);
    referee.judge(world.now(), states);
    r.collisions = referee.collisions_now();
    if (!r.collisions.empty()) {
      r.state = FailureState::collision;
      break;
    }
    if (ego.stage() == Stage::completed) {
      r.state = FailureState::completed;
      break;
    }
    // A return is State 2 once the ego is back in its lane; a collision on the way back is State 3.
    if (ego.stats().returns > 0 && ego.stage() != Stage::returning) {
      r.state = FailureState::returned;
      break;
    }
    if (ego.finished()) break;  // aborted: not a Section 6.3 outcome (it does not happen without give_up)
  }
  r.stats = ego.stats();
  if (r.state == FailureState::no_merge && r.stats.returns > 0) r.state = FailureState::returned;
  r.violations = referee.violations();
  r.time_cost_s = to_seconds(world.now());
  return r;
}

}  // namespace row::sim
