#include "row/sim/merge_trial.hpp"

#include "row/sim/traffic.hpp"

namespace row::sim {

World make_merge_world(const MergeTrialSetup& s, std::uint64_t seed) {
  Rng rng(seed);
  Rng traffic_rng = rng.split();
  World world(s.params, s.step);

  VehicleSetup ego;
  ego.id = ego_id;
  ego.lane = 1;
  ego.target_lane = 2;
  ego.position_m = 0.0;
  ego.speed_mps = s.ego_speed_mps;
  ego.desired_speed_mps = s.ego_speed_mps;
  ego.role = Role::merging;
  ego.strategy = s.strategy;
  world.add(ego, rng.split());

  // Enough traffic behind the ego for it to drop back through for the whole trial.
  TrafficSpec traffic;
  traffic.lane = 2;
  traffic.flow_veh_h = s.flow_veh_h;
  traffic.speed_mps = s.lane_speed_mps;
  traffic.to_m = s.params.search_horizon_m + 100.0;
  traffic.from_m = -(s.params.search_horizon_m + 200.0 + s.params.drop_back_speed_delta_mps * to_seconds(s.time_cap));
  traffic.responder = s.responder;
  traffic.consent_probability = s.consent_probability;
  for (const auto& v : generate_traffic(traffic, s.params, traffic_rng)) world.add(v, rng.split());
  return world;
}

MergeTrialResult run_merge_trial(const MergeTrialSetup& s, std::uint64_t seed) {
  World world = make_merge_world(s, seed);
  MergeTrialResult r;
  r.vehicles = world.vehicles().size();
  const Vehicle& ego = *world.vehicles().front();
  Referee referee(s.params);
  world.on_message = [&](const Message& m, Time) { referee.observe(m); };
  while (world.now() < s.time_cap) {
    world.step();
    ++r.steps;
    const auto states = world.states();
    referee.judge(world.now(), states);
    r.collisions = find_collisions(states, world.now(), s.params);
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
