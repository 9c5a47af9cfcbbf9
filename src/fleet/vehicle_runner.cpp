#include "row/fleet/vehicle_runner.hpp"

#include <algorithm>
#include <chrono>

#include "row/protocol/message_text.hpp"

namespace row::fleet {

std::vector<Topic> vehicle_subscriptions() {
  return {Topic::vehicle_state,  Topic::merge_intent, Topic::merge_request,
          Topic::merge_response, Topic::merge_status, Topic::clock_tick};
}

const char* to_string(VehicleExit e) noexcept {
  switch (e) {
    case VehicleExit::ok: return "ok";
    case VehicleExit::setup_error: return "setup_error";
    case VehicleExit::clock_lost: return "clock_lost";
    case VehicleExit::interrupted: return "interrupted";
    case VehicleExit::merge_not_completed: return "merge_not_completed";
    case VehicleExit::merge_aborted: return "merge_aborted";
    case VehicleExit::crashed: return "crashed";
  }
  return "unknown";
}

LockstepVehicle::LockstepVehicle(const scenario::Plan& plan, std::size_t index, transport::Transport& transport,
                                 RunClock wall, RunnerOptions options)
    : plan_(plan),
      index_(index),
      transport_(transport),
      options_(options),
      wall_(std::move(wall)),
      host_(plan.vehicles[index].setup, plan.params, Rng(plan.vehicles[index].seed), plan.channel_faults,
            scenario::channel_seed(plan.vehicles[index].seed), plan.step),
      inbox_(plan.step) {
  for (const auto& v : plan.vehicles) scenario_ids_.insert(v.setup.id);
}

bool LockstepVehicle::step_and_write(Time now) {
  const HostStep& out = host_.step(now, plan_.step);
  if (!out.alive) return false;
  for (const auto& m : out.sent) publish(m, now);
  for (const auto& m : out.raw) transport_.backend().write(m);  // past validation, uncounted
  publish(host_.vehicle().state(), now);
  return true;
}

bool LockstepVehicle::older_than_known(const VehicleState& s) const {
  const auto it = host_.perceived().find(s.id);
  return it != host_.perceived().end() && s.stamp < it->second.state.stamp;
}

VehicleExit LockstepVehicle::stop_living(const std::atomic<bool>& stop, std::string& why) {
  if (host_.liveness() == Liveness::crashed) {
    why = "crashed by its fault agent";
    return VehicleExit::crashed;
  }
  // Frozen: alive and silent. Stay until the run's closing tick, a stop, or no tick for a wait bound.
  why = "frozen by its fault agent";
  const Step last = plan_.until / plan_.step;
  auto seen = latest_tick_ ? latest_tick_->step : 0;
  Time deadline = wall_.now() + options_.wait_bound;
  while (wall_.now() < deadline) {
    if (!pump(stop)) return VehicleExit::interrupted;
    if (latest_tick_ && static_cast<Step>(latest_tick_->step) >= last) break;
    if (latest_tick_ && latest_tick_->step != seen) {
      seen = latest_tick_->step;
      deadline = wall_.now() + options_.wait_bound;
    }
  }
  return VehicleExit::ok;
}

void LockstepVehicle::publish(const Message& m, Time now) {
  transport_.publish(m, now);
  ++written_;
}

bool LockstepVehicle::pump(const std::atomic<bool>& stop) {
  if (stop.load()) return false;
  transport_.wait_for(std::chrono::milliseconds{50});
  scratch_.clear();
  // Validation judges stamps against the newest tick's time: in lockstep, time is the clock master's.
  const Time now = latest_tick_ ? latest_tick_->time : Time{0};
  transport_.drain(now, scratch_);
  for (auto& item : scratch_) {
    if (auto* event = std::get_if<transport::PeerEvent>(&item)) {
      if (!event->alive) host_.lose(event->peer);
      continue;
    }
    const Message& m = std::get<Message>(item);
    if (const auto* tick = std::get_if<ClockTick>(&m)) {
      if (!latest_tick_ || tick->step > latest_tick_->step) latest_tick_ = *tick;
      continue;
    }
    if (std::holds_alternative<StepReport>(m)) continue;
    if (sender_of(m) == plan_.vehicles[index_].setup.id) continue;  // our own, should a vendor echo it
    // Lockstep is a run of the scenario's vehicles: a sample in another name is counted in no step's total, and
    // filed it would complete a step before all of it came (docs/fleet.md, "What a run without --secure trusts").
    if (scenario_ids_.count(sender_of(m)) == 0) continue;
    inbox_.add(m);
  }
  return true;
}

VehicleExit LockstepVehicle::run(const std::atomic<bool>& stop, std::string& why) {
  const Step last = plan_.until / plan_.step;  // steps 0 .. last-1
  const std::size_t others = plan_.vehicles.size() - 1;
  const VehicleId& self = plan_.vehicles[index_].setup.id;

  // Join: the initial state (step -1) reaches every vehicle from the transient-local history, however late it
  // matches; "ready" once every other vehicle's initial state is here.
  written_ = 0;
  publish(host_.vehicle().state(), Time{0});
  std::uint32_t written_previous = written_;
  Time deadline = wall_.now() + options_.wait_bound;
  while (inbox_.count(-1) < others) {
    if (!pump(stop)) return VehicleExit::interrupted;
    if (wall_.now() > deadline) {
      why = "heard " + std::to_string(inbox_.count(-1)) + " of " + std::to_string(others) + " vehicles at start-up";
      return VehicleExit::clock_lost;
    }
  }
  transport_.publish(StepReport{self, ready_report, 0}, Time{0});

  for (Step k = 0; k < last; ++k) {
    // Wait for tick k and for every sample of step k-1 (expected counts our own, which we do not receive).
    deadline = wall_.now() + options_.wait_bound;
    auto complete = [&] {
      return latest_tick_ && static_cast<Step>(latest_tick_->step) >= k &&
             inbox_.count(k - 1) + written_previous >= latest_tick_->expected_samples;
    };
    while (!complete()) {
      if (!pump(stop)) return VehicleExit::interrupted;
      if (wall_.now() > deadline) {
        why = latest_tick_ && static_cast<Step>(latest_tick_->step) >= k
                  ? "step " + std::to_string(k) + ": " + std::to_string(inbox_.count(k - 1) + written_previous) +
                        " of " + std::to_string(latest_tick_->expected_samples) + " samples of the previous step"
                  : "no tick " + std::to_string(k) + " within " + std::to_string(options_.wait_bound.count()) + " ms";
        return VehicleExit::clock_lost;
      }
    }
    const Time now = step_time(k, plan_.step);
    host_.hear(now, inbox_.take(k - 1), k > 0);  // the initial states (step -1) are known before the run
    written_ = 0;
    if (!step_and_write(now)) return stop_living(stop, why);
    written_previous = written_;
    transport_.publish(StepReport{self, static_cast<std::uint64_t>(k + 1), written_}, now);
  }
  // Stay until the master's closing tick (step == last): it comes once the fleet holds every sample of the run,
  // and until then our writers' histories must exist for retransmission. A missing closing tick is no error.
  deadline = wall_.now() + options_.wait_bound;
  while (!(latest_tick_ && static_cast<Step>(latest_tick_->step) >= last) && wall_.now() < deadline) {
    if (!pump(stop)) return VehicleExit::interrupted;
  }

  const VehicleExit end = outcome();
  if (end == VehicleExit::merge_not_completed)
    why = std::string("ended in stage ") + to_string(host_.vehicle().strategy()->stage());
  return end;
}

VehicleExit LockstepVehicle::outcome() const {
  if (const auto* s = host_.vehicle().strategy()) {
    if (s->stage() == Stage::completed) return VehicleExit::ok;
    if (s->stage() == Stage::aborted) return VehicleExit::merge_aborted;
    return VehicleExit::merge_not_completed;
  }
  return VehicleExit::ok;
}

std::string LockstepVehicle::join_missing() const {
  const std::set<VehicleId> heard = inbox_.senders(-1);
  std::string missing;
  for (const auto& v : plan_.vehicles) {
    if (v.setup.id != plan_.vehicles[index_].setup.id && heard.count(v.setup.id) == 0) {
      missing += (missing.empty() ? "" : ", ") + v.setup.id;
    }
  }
  return "heard " + std::to_string(heard.size()) + " of " + std::to_string(plan_.vehicles.size() - 1) + " vehicles" +
         (missing.empty() ? std::string() : " (not " + missing + ")");
}

VehicleExit LockstepVehicle::join_realtime(const std::atomic<bool>& stop, std::string& why,
                                           std::chrono::milliseconds bound) {
  const std::size_t others = plan_.vehicles.size() - 1;
  const VehicleId& self = plan_.vehicles[index_].setup.id;
  const auto republish = std::chrono::milliseconds{100};
  ready_ = false;
  Time deadline = wall_.now() + bound;
  Time next_state = wall_.now();
  while (!latest_tick_) {             // the fleet's tick 0: every vehicle is ready
    if (wall_.now() >= next_state) {  // the same sample each time: receivers keep one copy (StepInbox)
      transport_.publish(host_.vehicle().state(), Time{0});
      next_state = wall_.now() + republish;
    }
    if (!pump(stop)) {
      why = ready_ ? "while joining: ready, no start of the run (tick 0) yet" : "while joining: " + join_missing();
      return VehicleExit::interrupted;
    }
    if (!ready_ && inbox_.count(-1) >= others) {
      transport_.publish(StepReport{self, ready_report, 0}, Time{0});
      ready_ = true;
      deadline = wall_.now() + options_.wait_bound;  // ready once: from here on only the fleet's tick 0 is awaited
    }
    if (wall_.now() > deadline) {
      why = ready_ ? "no start of the run (tick 0) within " + std::to_string(options_.wait_bound.count()) + " ms"
                   : join_missing() + " at start-up";
      return VehicleExit::clock_lost;
    }
  }
  joined_ = true;
  return VehicleExit::ok;
}

VehicleExit LockstepVehicle::run_realtime(const std::atomic<bool>& stop, const RunClock& clock, std::string& why) {
  const Step last = plan_.until / plan_.step;
  Step k = std::max<Step>(0, clock.now() / plan_.step);                      // a late starter joins at the current step
  if (!joined_) publish(host_.vehicle().state(), step_time(k, plan_.step));  // joined: every peer has it already
  for (; k < last; ++k) {
    const Time now = step_time(k, plan_.step);
    clock.sleep_until(now);
    if (stop.load()) return VehicleExit::interrupted;
    latest_tick_ = ClockTick{static_cast<std::uint64_t>(k), now, 0};  // the time validation judges stamps by
    scratch_.clear();
    transport_.drain(now, scratch_);
    for (auto& item : scratch_) {
      if (auto* event = std::get_if<transport::PeerEvent>(&item)) {
        if (!event->alive) host_.lose(event->peer);
      } else if (const Message& m = std::get<Message>(item); !std::holds_alternative<ClockTick>(m) &&
                                                             sender_of(m) != plan_.vehicles[index_].setup.id &&
                                                             written_in_step(m, plan_.step)) {
        inbox_.add(m);
      }
    }
    std::vector<Message> arrived;
    for (auto& m : inbox_.take(k)) {  // everything that has arrived, whatever step it was written in
      const auto* s = std::get_if<VehicleState>(&m);
      if (s && older_than_known(*s)) continue;
      arrived.push_back(std::move(m));
    }
    host_.hear(now, arrived, k > 0);
    if (!step_and_write(now)) return stop_living(stop, why);
  }
  const VehicleExit end = outcome();
  if (end == VehicleExit::merge_not_completed)
    why = std::string("ended in stage ") + to_string(host_.vehicle().strategy()->stage());
  return end;
}

}  // namespace row::fleet
