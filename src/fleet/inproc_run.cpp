#include "row/fleet/inproc_run.hpp"

#include <algorithm>

#include "row/sim/world.hpp"

namespace row::fleet {

std::vector<LostVehicle> run_inproc(const scenario::Plan& plan, const StepSink& sink) {
  sim::World world(plan.params, plan.step);
  world.set_channel_faults(plan.channel_faults);
  for (const auto& v : plan.vehicles) world.add(v.setup, Rng(v.seed), scenario::channel_seed(v.seed));
  StepInbox inbox(plan.step);
  std::vector<Message> initial;
  for (const auto& s : world.states()) inbox.add(s);
  sink(-1, inbox.take(-1));
  world.on_message = [&](const Message& m, Time) { inbox.add(m); };
  const Step last = plan.until / plan.step;
  std::vector<LostVehicle> lost;
  for (Step k = 0; k < last; ++k) {
    world.step();
    for (const auto& h : world.hosts()) {
      const bool known = std::any_of(lost.begin(), lost.end(), [&](const LostVehicle& l) { return l.id == h.id(); });
      if (h.liveness() != Liveness::alive && !known) {
        lost.push_back({h.id(), k, h.liveness() == Liveness::crashed ? "crashed" : "frozen"});
      }
    }
    sink(k, inbox.take(k));
  }
  return lost;
}

}  // namespace row::fleet
