#include "row/fleet/inproc_run.hpp"

#include "row/sim/world.hpp"

namespace row::fleet {

void run_inproc(const scenario::Plan& plan, const StepSink& sink) {
  sim::World world(plan.params, plan.step);
  for (const auto& v : plan.vehicles) world.add(v.setup, Rng(v.seed));
  StepInbox inbox(plan.step);
  std::vector<Message> initial;
  for (const auto& s : world.states()) inbox.add(s);
  sink(-1, inbox.take(-1));
  world.on_message = [&](const Message& m, Time) { inbox.add(m); };
  const Step last = plan.until / plan.step;
  for (Step k = 0; k < last; ++k) {
    world.step();
    sink(k, inbox.take(k));
  }
}

}  // namespace row::fleet
