#include "row/sim/merge_trial.hpp"

#include <random>

#include "row/sim/traffic.hpp"

namespace row::sim {

std::vector<SeededVehicle> merge_trial_vehicles(const MergeTrialSetup& s, std::uint64_t seed) {
  // The seeds are successive outputs of one mt19937_64 seeded `seed`: the first seeds the traffic, the others the
  // vehicles in order. (The same values as Rng(seed).split() called in that order.)
  std::mt19937_64 seeds(seed);
  Rng traffic_rng(seeds());
  std::vector<SeededVehicle> out;

  VehicleSetup ego;
  ego.id = ego_id;
  ego.lane = 1;
  ego.target_lane = 2;
  ego.position_m = 0.0;
  ego.speed_mps = s.ego_speed_mps;
  ego.desired_speed_mps = s.ego_speed_mps;
  ego.role = Role::merging;
  ego.strategy = s.strategy;
  out.push_back({ego, seeds()});

  // Enough traffic behind the ego for it to drop back through for the whole trial.
  TrafficSpec traffic;
  traffic.lane = 2;
  traffic.flow_veh_h = s.flow_veh_h;
  traffic.speed_mps = s.lane_speed_mps;
  traffic.to_m = s.params.search_horizon_m + 100.0;
  traffic.from_m = -(s.params.search_horizon_m + 200.0 + s.params.drop_back_speed_delta_mps * to_seconds(s.time_cap));
  traffic.responder = s.responder;
  traffic.consent_probability = s.consent_probability;
  for (const auto& v : generate_traffic(traffic, s.params, traffic_rng)) out.push_back({v, seeds()});
  return out;
}

std::uint64_t merge_channel_seed(std::uint64_t vehicle_seed) noexcept {
  // scenario::channel_seed: vehicle_seed(vehicle_seed ^ 0xC4A77E1FA017, 0), SplitMix64 with one golden-ratio step.
  std::uint64_t z = (vehicle_seed ^ 0xC4A77E1FA017ULL) + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

World make_merge_world(const MergeTrialSetup& s, const std::vector<SeededVehicle>& vehicles) {
  World world(s.params, s.step);
  world.set_channel_faults(s.channel_faults);  // before add(): each receiver gets its channel as it is added
  for (const auto& v : vehicles) world.add(v.setup, Rng(v.seed), merge_channel_seed(v.seed));
  return world;
}

World make_merge_world(const MergeTrialSetup& s, std::uint64_t seed) {
  return make_merge_world(s, merge_trial_vehicles(s, seed));
}

MergeTrialResult run_merge_trial(const MergeTrialSetup& s, std::uint64_t seed) {
  World world = make_merge_world(s, seed);
  MergeTrialResult r;
  r.vehicles = world.hosts().size();
  const Vehicle& ego = world.hosts().front().vehicle();
  Referee referee(s.params);
  std::vector<VehicleState> states;                                     // every step's, in one buffer
  world.on_sent = [&](const Message& m, Time) { referee.observe(m); };  // states: judged below
  while (world.now() < s.time_cap) {
    world.step();
    ++r.steps;
    world.states(states);
    referee.judge(world.now(), states);
    r.collisions = referee.collisions_now();
    if (!r.collisions.empty() || ego.strategy()->finished()) break;
  }
  r.violations = referee.violations();
  r.stats = ego.strategy()->stats();
  r.final_stage = ego.strategy()->stage();
  r.completed = r.final_stage == Stage::completed;
  r.time_cost_s = r.stats.completed_at ? to_seconds(*r.stats.completed_at) : to_seconds(world.now());
  return r;
}

}  // namespace row::sim
