#include "fleet_run.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <set>
#include <thread>
#include <variant>

#include "children.hpp"
#include "plan_options.hpp"
#include "row/fleet/foreign_run.hpp"
#include "row/fleet/lockstep_supervisor.hpp"
#include "row/fleet/vehicle_runner.hpp"
#include "row/transport/transport.hpp"

namespace row::cli {
namespace {

using Clock = std::chrono::steady_clock;

void show_progress(fleet::Step done, fleet::Step last, const scenario::Plan& plan) {
  std::fprintf(stderr, "\r  step %lld/%lld  t = %6.1f s", static_cast<long long>(done + 1),
               static_cast<long long>(last), to_seconds(plan.step * (done + 1)));
  std::fflush(stderr);
}

/// Records a vehicle process that did not end well, seen at run time `at`.
void note_exit(FleetResult& result, const ChildExit& e, Time at) {
  result.vehicle_exits.push_back(e.describe());
  result.vehicle_exit_times.push_back(std::max(Time{0}, at));
}

void print_join(std::size_t vehicles, double ready_s) {
  // Progress, not a result: on stderr, so that a command's stdout holds only its result (`--json`).
  std::fprintf(stderr, "Join: all %zu vehicles ready after %.2f s wall\n", vehicles, ready_s);
}

/// Another run on this run's domain (ForeignRunWatch): the run is refused (exit 2), naming the domain. The fleet
/// writes one tick 0 as it leaves, so that the other run's fleet learns of it too (its vehicles, past tick 0,
/// ignore it) even when this fleet's vehicles are ended before the other fleet has read anything of theirs.
bool refuse_foreign(const fleet::ForeignRunWatch& watch, const scenario::Plan& plan, transport::Transport& t,
                    FleetResult& result) {
  if (!watch.sign()) return false;
  t.publish(ClockTick{0, Time{0}, 0}, Time{0});
  result.end = FleetResult::End::setup_error;
  result.why = "domain " + std::to_string(plan.domain_id) + " is shared with another run (" + *watch.sign() +
               "); give each run a domain of its own (--domain)";
  return true;
}

/// @return whether `m` is a vehicle's initial state (stamp 0: "step -1").
bool initial_state(const Message& m, const scenario::Plan& plan) {
  return std::holds_alternative<VehicleState>(m) && fleet::written_in_step(m, plan.step) == -1;
}

std::set<VehicleId> ids_of(const scenario::Plan& plan) {
  std::set<VehicleId> ids;
  for (const auto& v : plan.vehicles) ids.insert(v.setup.id);
  return ids;
}

/// Real time, before the clock starts: the lockstep join (docs/fleet.md). Waits until every vehicle has reported
/// ready (it holds every other's initial state), within the start-up bound, then writes tick 0: run time 0 is now.
/// The initial states read meanwhile go to `initial`. @return the epoch, or std::nullopt with `result` saying why.
/// Opens the fleet's participant anew; on failure sets `result` to a set-up error and returns null.
using FleetReopen = std::function<std::unique_ptr<transport::Transport>(FleetResult& result)>;

/// @return the ids not in `ready`, in id order.
std::vector<VehicleId> missing_from(const std::set<VehicleId>& ids, const std::set<VehicleId>& ready) {
  std::vector<VehicleId> missing;
  for (const auto& id : ids) {
    if (ready.count(id) == 0) missing.push_back(id);
  }
  return missing;
}

bool restarts_secure_fastdds(const scenario::Plan& plan, const FleetSettings& settings) {
  return settings.secure.has_value() && plan.vendor == "fastdds";
}

std::optional<std::chrono::system_clock::time_point> await_realtime_join(
    const scenario::Plan& plan, const FleetSettings& settings, const std::atomic<bool>& stop,
    std::unique_ptr<transport::Transport>& transport, const FleetReopen& reopen, Children& children,
    fleet::ForeignRunWatch& watch, std::vector<Message>& initial, FleetResult& result, Clock::time_point started) {
  const std::set<VehicleId> ids = ids_of(plan);
  std::set<VehicleId> ready;
  std::vector<transport::Incoming> in;
  auto attempt_start = Clock::now();
  while (ready.size() < ids.size()) {
    if (restarts_secure_fastdds(plan, settings) && Clock::now() - attempt_start > fleet::secure_fastdds_restart) {
      // The fleet's participant may be half of a pair whose handshake never completes (docs/security.md, "Known
      // issue"): a new participant, a new watch (the vehicles' ready reports come again to it), the same bound.
      std::fprintf(stderr, "row fleet: starting over with a new participant: not ready after %lld ms from %s\n",
                   static_cast<long long>(
                       std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - attempt_start).count()),
                   fleet::id_list(missing_from(ids, ready)).c_str());
      transport.reset();
      transport = reopen(result);
      if (!transport) return std::nullopt;
      watch = fleet::ForeignRunWatch(ids);
      ready.clear();
      attempt_start = Clock::now();
    }
    transport::Transport& t = *transport;
    if (stop.load()) {
      result.end = FleetResult::End::interrupted;
      result.why = "interrupted";
      return std::nullopt;
    }
    t.wait_for(std::chrono::milliseconds{20});
    in.clear();
    t.drain(Time{0}, in);
    for (const auto& item : in) {
      const auto* m = std::get_if<Message>(&item);
      if (!m) continue;
      if (const auto* r = std::get_if<StepReport>(m)) {
        watch.on_report(*r);
        if (r->step == fleet::ready_report && ids.count(r->vehicle) > 0) ready.insert(r->vehicle);
      } else if (const auto* tick = std::get_if<ClockTick>(m)) {
        watch.on_tick(*tick);
      } else {
        initial.push_back(*m);
      }
    }
    if (refuse_foreign(watch, plan, t, result)) return std::nullopt;
    for (const auto& e : children.poll()) {
      result.end = FleetResult::End::vehicle_failed;
      result.why = "vehicle " + e.describe() + " before the end of the run";
      note_exit(result, e, Time{0});
    }
    if (result.end != FleetResult::End::completed) return std::nullopt;
    if (Clock::now() - started > settings.startup_bound) {
      result.end = FleetResult::End::stalled;
      result.why = "start-up: not ready within " + std::to_string(settings.startup_bound.count()) + " ms from " +
                   fleet::id_list(missing_from(ids, ready));
      return std::nullopt;
    }
  }
  transport->publish(ClockTick{0, Time{0}, 0}, Time{0});
  const auto epoch = std::chrono::system_clock::now();
  watch.started();
  result.ready_s = std::chrono::duration<double>(Clock::now() - started).count();
  print_join(ids.size(), *result.ready_s);
  return epoch;
}

/// Real time has no step reports: a vehicle is alive while its states arrive. One whose states have been missing
/// for the loss bound while others' came (stopped, frozen, cut off) is lost, as a silent one in lockstep; when
/// nobody's come (the fleet itself, or the whole host, stalled) nobody is.
class RealtimeLiveness {
 public:
  explicit RealtimeLiveness(const scenario::Plan& plan) {
    for (const auto& id : ids_of(plan)) last_heard_[id] = Time{0};
  }
  void heard(const Message& m, Time now) {
    if (const auto* s = std::get_if<VehicleState>(&m); s && last_heard_.count(s->id) > 0) last_heard_[s->id] = now;
  }
  /// The vehicle is no longer watched (it exited, or was lost).
  void forget(const VehicleId& id) { last_heard_.erase(id); }
  /// @return the vehicles last heard more than `bound` before the most recently heard one; they are forgotten.
  std::vector<VehicleId> silent(std::chrono::milliseconds bound) {
    Time newest{0};
    for (const auto& [id, at] : last_heard_) newest = std::max(newest, at);
    std::vector<VehicleId> out;
    for (auto it = last_heard_.begin(); it != last_heard_.end();) {
      if (newest - it->second > bound) {
        out.push_back(it->first);
        it = last_heard_.erase(it);
      } else {
        ++it;
      }
    }
    return out;
  }

 private:
  std::map<VehicleId, Time> last_heard_;
};

/// @return whether a vehicle ended as a vehicle may: ran to the end, with or without its lane change.
bool lane_change_outcome(const ChildExit& e) {
  using fleet::VehicleExit;
  return e.signal == 0 &&
         (e.code == static_cast<int>(VehicleExit::ok) || e.code == static_cast<int>(VehicleExit::merge_not_completed) ||
          e.code == static_cast<int>(VehicleExit::merge_aborted));
}

// Real time: no clock master. Step k is released, with whatever arrived, once the run time passes the start of
// step k+2 plus a 200 ms grace; the observer returns when it releases the last step, two steps and 200 ms after
// that step's start.
void run_realtime_observer(const scenario::Plan& plan, const FleetSettings& settings, const std::atomic<bool>& stop,
                           transport::Transport& t, Children& children, fleet::ForeignRunWatch& watch,
                           std::chrono::system_clock::time_point epoch, const std::vector<Message>& initial,
                           const fleet::StepSink& on_step, const LossSink& on_lost, FleetResult& result) {
  using std::chrono::system_clock;
  const fleet::Step last = plan.until / plan.step;
  const auto grace = std::chrono::milliseconds{200};
  fleet::StepInbox inbox(plan.step);
  for (const auto& m : initial) inbox.add(m);
  RealtimeLiveness liveness(plan);
  // A joining vehicle writes its initial state until it hears tick 0, so copies land shortly after the start; one
  // that comes a loss bound later (a vehicle that had not heard the start for that long would be lost anyway) is
  // another run's. Copies before that are ours, and dropped once step -1 is released.
  const auto late_initial = settings.loss_bound;
  std::set<VehicleId> lost;
  auto lose = [&](const VehicleId& id, fleet::Step step, const std::string& why) {
    if (!lost.insert(id).second) return;
    liveness.forget(id);
    if (on_lost) on_lost({id, step, why});
    result.lost.push_back({id, step, why});
  };
  std::vector<transport::Incoming> in;
  fleet::Step next = -1;
  while (next < last) {
    if (stop.load()) {
      result.end = FleetResult::End::interrupted;
      result.why = "interrupted";
      return;
    }
    t.wait_for(std::chrono::milliseconds{20});
    const auto run_time = std::chrono::duration_cast<Time>(system_clock::now() - epoch);
    in.clear();
    t.drain(run_time, in);
    for (const auto& item : in) {
      const auto* m = std::get_if<Message>(&item);
      if (!m) continue;
      if (const auto* r = std::get_if<StepReport>(m)) {
        watch.on_report(*r);
      } else if (const auto* tick = std::get_if<ClockTick>(m)) {
        watch.on_tick(*tick);
      } else if (initial_state(*m, plan) && next >= 0) {  // step -1 is recorded: a copy, or another run's
        if (run_time > late_initial) watch.on_late_initial_state(sender_of(*m));
      } else if (lost.count(sender_of(*m)) == 0) {  // nothing of a lost vehicle is part of the run
        liveness.heard(*m, run_time);
        inbox.add(*m);
      }
    }
    if (refuse_foreign(watch, plan, t, result)) return;
    for (const auto& id : liveness.silent(settings.loss_bound)) {
      lose(id, std::max<fleet::Step>(next, 0),
           "no state within " + std::to_string(settings.loss_bound.count()) + " ms");
      children.kill_one(id);  // ours and stopped or frozen: it must not come back into the run it left
    }
    while (next < last && run_time > fleet::step_time(next + 2, plan.step) + grace) {
      on_step(next, inbox.take(next));
      result.steps = ++next;
    }
    for (const auto& e : children.poll()) {
      liveness.forget(e.name);
      if (lane_change_outcome(e)) continue;
      if (e.signal != 0) {  // killed after the join: lost; in real time the others just stop hearing it
        lose(e.name, std::max<fleet::Step>(next, 0), "exited: " + e.describe());
        note_exit(result, e, run_time);
        continue;
      }
      result.end = FleetResult::End::vehicle_failed;
      result.why = "vehicle " + e.describe() + " before the end of the run";
      note_exit(result, e, run_time);
      return;
    }
    if (settings.progress) show_progress(next - 1, last, plan);
  }
}

// How long a vehicle waits for the clock: a step may take the step bound plus the loss bound (the clock waits for a
// silent vehicle), the join the fleet's start-up bound; the fleet's own bounds end a stalled run before this.
std::chrono::milliseconds vehicle_wait_bound(const FleetSettings& settings) {
  return std::max(settings.step_bound + settings.loss_bound, settings.startup_bound);
}

// The command line of vehicle i: `row vehicle --index=i` with the fleet's scenario flags.
// Real time: `--join`, run time 0 is the fleet's tick 0 after the join; lockstep ignores the epoch.
std::vector<std::string> vehicle_argv(const FleetSettings& settings, std::size_t i, bool realtime, long long epoch_ns) {
  std::vector<std::string> argv{settings.self_exe, "vehicle", "--index=" + std::to_string(i),
                                // A tick may wait for the loss bound (a silent vehicle) on top of the step bound;
                                // the join may take as long as the fleet's start-up bound.
                                "--wait-bound=" + std::to_string(vehicle_wait_bound(settings).count()),
                                realtime ? std::string{"--join"} : "--epoch-ns=" + std::to_string(epoch_ns)};
  argv.insert(argv.end(), settings.vehicle_args.begin(), settings.vehicle_args.end());
  return argv;
}

bool starts(const FleetSettings& settings, std::size_t i) {
  if (!settings.spawn) return false;
  if (!settings.own_vehicles) return true;
  const auto& own = *settings.own_vehicles;
  return std::find(own.begin(), own.end(), i) != own.end();
}

/// Starts this host's vehicles, one every settings.spawn_interval (all at once when it is zero or the run is real
/// time): call start_due() from the supervision loop.
class Spawner {
 public:
  Spawner(const scenario::Plan& plan, const FleetSettings& settings, long long epoch_ns, Children& children)
      : plan_(plan), settings_(settings), epoch_ns_(epoch_ns), children_(children) {
    paced_ = plan.clock == scenario::ClockMode::lockstep && settings.spawn_interval.count() > 0;
    skip();
  }
  /// Starts every vehicle that is due. @return an error message when one could not be started.
  std::optional<std::string> start_due() {
    while (next_ < plan_.vehicles.size() && (!paced_ || Clock::now() >= due_)) {
      const std::size_t i = next_++;
      skip();
      if (auto error =
              children_.spawn(plan_.vehicles[i].setup.id,
                              vehicle_argv(settings_, i, plan_.clock == scenario::ClockMode::realtime, epoch_ns_))) {
        return error;
      }
      due_ = Clock::now() + settings_.spawn_interval;
    }
    return std::nullopt;
  }
  bool done() const noexcept { return next_ >= plan_.vehicles.size(); }

 private:
  void skip() {
    while (next_ < plan_.vehicles.size() && !starts(settings_, next_)) ++next_;
  }
  const scenario::Plan& plan_;
  const FleetSettings& settings_;
  long long epoch_ns_;
  Children& children_;
  bool paced_ = false;
  std::size_t next_ = 0;
  Clock::time_point due_ = Clock::now();
};

}  // namespace

FleetResult run_part(const scenario::Plan& plan, const FleetSettings& settings, const std::atomic<bool>& stop) {
  FleetResult result;
  const auto started = Clock::now();
  Children children;
  const auto epoch_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                            (std::chrono::system_clock::now() + std::chrono::seconds{2}).time_since_epoch())
                            .count();
  Spawner spawner(plan, settings, epoch_ns, children);
  std::vector<ChildExit> exits;
  std::optional<Clock::time_point> first_exit;
  const auto follow = settings.step_bound + settings.loss_bound + std::chrono::seconds{5};
  while (result.end == FleetResult::End::completed && (children.running() > 0 || !spawner.done())) {
    if (stop.load()) {
      result.end = FleetResult::End::interrupted;
      result.why = "interrupted";
      break;
    }
    if (auto error = spawner.start_due()) {
      result.end = FleetResult::End::setup_error;
      result.why = *error;
      break;
    }
    for (auto& e : children.poll()) exits.push_back(std::move(e));
    if (!exits.empty() && !first_exit) first_exit = Clock::now();
    if (first_exit && Clock::now() - *first_exit > follow) {
      result.end = FleetResult::End::stalled;
      result.why = std::to_string(children.running()) + " vehicles still running " + std::to_string(follow.count()) +
                   " ms after the first one left";
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds{100});
  }
  for (auto& e : children.end_all(std::chrono::milliseconds{2000})) exits.push_back(std::move(e));
  for (const auto& e : exits) {
    if (lane_change_outcome(e)) continue;
    result.vehicle_exits.push_back(e.describe());
    if (result.end == FleetResult::End::completed) {
      result.end = FleetResult::End::vehicle_failed;
      result.why = "vehicle " + e.describe();
    }
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
  return result;
}

/// Lockstep: what the fleet read, filed: reports to the clock master, a tick (another master's) and any sample of a
/// vehicle not in the scenario or a late initial state to the watch for another run, the rest for release.
void file_samples(const scenario::Plan& plan, const std::vector<transport::Incoming>& in,
                  fleet::LockstepSupervisor& run, fleet::ForeignRunWatch& watch, fleet::ForeignIds& foreign,
                  FleetResult& result) {
  for (const auto& item : in) {
    const auto* m = std::get_if<Message>(&item);
    if (!m) continue;
    if (const auto* r = std::get_if<StepReport>(m)) {
      watch.on_report(*r);
      run.on_report(*r);
    } else if (const auto* tick = std::get_if<ClockTick>(m)) {
      watch.on_tick(*tick);
    } else if (foreign.foreign(*m)) {
      result.foreign = foreign.ids();  // counted in no step: filed, it would complete a step early
    } else if (initial_state(*m, plan) && run.awaited() >= 0) {  // tick 0 waited for every initial state
      watch.on_late_initial_state(sender_of(*m));
    } else {
      run.on_sample(*m);
    }
  }
}

/// Lockstep: vehicle processes that ended. A vehicle leaves only after the closing tick, so any exit now is early:
/// lost, and the others go on (crashed or killed mid-run), or the run fails (the supervisor says which).
void on_exits(const scenario::Plan& plan, const std::vector<ChildExit>& exits, fleet::LockstepSupervisor& run,
              const std::function<void(const fleet::LostVehicle&)>& lost, FleetResult& result) {
  for (const auto& e : exits) {
    const fleet::Step awaited = run.awaited();
    if (const auto l = run.on_exit(e.name, e.describe())) {
      lost(*l);
      note_exit(result, e, fleet::step_time(awaited, plan.step));
      continue;
    }
    result.end = FleetResult::End::vehicle_failed;
    result.why = "vehicle " + e.describe() + " before the end of the run";
    note_exit(result, e, fleet::step_time(std::max<fleet::Step>(awaited, 0), plan.step));
  }
}

/// Lockstep: the clock master's loop over the supervisor (row/fleet/lockstep_supervisor.hpp): reads the transport
/// and the children, feeds the supervisor with the time, publishes its ticks and ends the vehicles it loses.
void run_lockstep(const scenario::Plan& plan, const FleetSettings& settings, const std::atomic<bool>& stop,
                  transport::Transport& t, Children& children, Spawner& spawner, fleet::ForeignRunWatch& watch,
                  Clock::time_point started, const fleet::StepSink& on_step, const LossSink& on_lost,
                  FleetResult& result) {
  const fleet::Step last = plan.until / plan.step;
  const auto elapsed = [started] { return std::chrono::duration_cast<Duration>(Clock::now() - started); };
  std::vector<VehicleId> ids;
  for (const auto& v : plan.vehicles) ids.push_back(v.setup.id);
  fleet::LockstepSupervisor run(ids, plan.step, last,
                                {settings.startup_bound, settings.step_bound, settings.loss_bound}, elapsed());
  fleet::ForeignIds foreign(plan);
  auto lost = [&](const fleet::LostVehicle& l) {
    if (on_lost) on_lost(l);
    result.lost.push_back(l);
  };
  auto last_progress = Clock::now();
  Time now{0};
  std::vector<transport::Incoming> in;
  while (!run.finished()) {
    if (stop.load()) {
      result.end = FleetResult::End::interrupted;
      result.why = "interrupted";
      break;
    }
    if (auto error = spawner.start_due()) {
      result.end = FleetResult::End::setup_error;
      result.why = *error;
      break;
    }
    t.wait_for(std::chrono::milliseconds{20});
    in.clear();
    t.drain(now, in);
    file_samples(plan, in, run, watch, foreign, result);
    if (refuse_foreign(watch, plan, t, result)) break;
    run.release([&](fleet::Step k, const std::vector<Message>& messages) {
      on_step(k, messages);
      result.steps = k + 1;
    });
    for (const ClockTick& tick : run.due_ticks(elapsed())) {
      now = tick.time;
      t.publish(tick, now);
      if (tick.step == 0) {  // every vehicle has heard every other's initial state: discovery is over
        result.ready_s = std::chrono::duration<double>(Clock::now() - started).count();
        watch.started();
        print_join(ids.size(), *result.ready_s);
      }
    }
    // Some vehicles reported the awaited step and some did not, for longer than the loss bound: the silent ones are
    // lost (frozen, cut off), and the run goes on without them.
    const auto verdict = run.on_deadline(elapsed());
    if (!verdict.lost.empty()) {
      for (const auto& l : verdict.lost) {
        lost(l);
        children.kill_one(l.id);  // ours and only slow: it must not go on writing into the run it left
      }
      continue;
    }
    if (verdict.stalled) {
      result.end = FleetResult::End::stalled;
      result.why = *verdict.stalled;
      break;
    }
    on_exits(plan, children.poll(), run, lost, result);
    if (result.end != FleetResult::End::completed) break;
    if (settings.progress && Clock::now() - last_progress > std::chrono::milliseconds{250}) {
      show_progress(run.released_through(), last, plan);
      last_progress = Clock::now();
    }
  }
  if (settings.progress) show_progress(run.released_through(), last, plan);
  if (result.end == FleetResult::End::completed) {
    t.publish(ClockTick{static_cast<std::uint64_t>(last), fleet::step_time(last, plan.step), 0}, now);  // closing
  }
}

/// `--vendor inproc`: the run in this process (fleet::run_inproc), its losses reported as a fleet's.
void run_inproc_fleet(const scenario::Plan& plan, const fleet::StepSink& on_step, const LossSink& on_lost,
                      FleetResult& result) {
  // In-process, every vehicle alive writes its state in every step: one that wrote none was crashed or frozen
  // by its fault agent in that step (run_inproc says which at the end).
  std::set<VehicleId> alive;
  std::set<VehicleId> gone;
  result.lost = fleet::run_inproc(plan, [&](fleet::Step k, const std::vector<Message>& m) {
    std::set<VehicleId> heard;
    for (const auto& x : m) {
      if (const auto* s = std::get_if<VehicleState>(&x)) heard.insert(s->id);
    }
    for (const auto& id : alive) {
      if (heard.count(id) > 0 || !gone.insert(id).second || !on_lost) continue;
      on_lost({id, k, "no state in step " + std::to_string(k)});
    }
    alive = std::move(heard);
    on_step(k, m);
    result.steps = k + 1;
  });
  if (on_lost) {
    for (const auto& l : result.lost) on_lost(l);  // the reasons
  }
}

/// The fleet's own participant (clock master, recorder, referee): loopback unless --network says otherwise.
/// @return the transport, or why it could not be opened.
std::variant<std::unique_ptr<transport::Transport>, std::string> open_fleet_transport(const scenario::Plan& plan,
                                                                                      const FleetSettings& settings) {
  transport::BackendConfig config;
  config.domain_id = plan.domain_id;
  config.participant_name = "fleet";
  config.vendor_config_file = settings.vendor_config;
  if (settings.secure) use_security(*settings.secure, "fleet", config);  // docs/security.md
  const std::string vendor = plan.vendor == "mixed" ? "cyclonedds" : plan.vendor;
  if (auto problem = apply_network(settings.network, vendor, config)) return *problem;  // docs/deployment.md
  auto opened = transport::Transport::open(vendor, config);
  if (auto* e = std::get_if<transport::Error>(&opened)) return e->message;
  return std::move(std::get<std::unique_ptr<transport::Transport>>(opened));
}

/// The run's end: every child ended and reaped; an exit that is neither a lane-change outcome nor ours is noted.
void reap(const scenario::Plan& plan, Children& children, FleetResult& result) {
  // Lost vehicles are no part of the run's end: a stopped or frozen one would never exit by itself.
  for (const auto& l : result.lost) children.kill_one(l.id);
  // Let the vehicles finish by themselves after a complete run; end them otherwise. Every child is reaped.
  auto exits = result.end == FleetResult::End::completed ? children.wait_all(std::chrono::milliseconds{10000})
                                                         : std::vector<ChildExit>{};
  for (auto& e : children.end_all(std::chrono::milliseconds{2000})) exits.push_back(e);
  for (const auto& e : exits) {
    // Exit codes 10/11 say how a merging vehicle's lane change ended: the summary reports that, not a failure.
    if (lane_change_outcome(e)) continue;
    if (result.end != FleetResult::End::completed && e.signal == SIGKILL) continue;  // we ended it
    note_exit(result, e, fleet::step_time(result.steps, plan.step));  // seen after the run's last released step
  }
}

FleetResult run_fleet(const scenario::Plan& plan, const FleetSettings& settings, const std::atomic<bool>& stop,
                      const fleet::StepSink& on_step, const LossSink& on_lost) {
  FleetResult result;
  const auto started = Clock::now();
  auto finish = [&](FleetResult r) {
    r.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
    if (settings.progress) std::fprintf(stderr, "\n");
    return r;
  };

  if (plan.vendor == "inproc") {
    run_inproc_fleet(plan, on_step, on_lost, result);
    return finish(result);
  }

  const FleetReopen open = [&plan, &settings](FleetResult& r) -> std::unique_ptr<transport::Transport> {
    auto opened = open_fleet_transport(plan, settings);
    if (auto* t = std::get_if<std::unique_ptr<transport::Transport>>(&opened)) return std::move(*t);
    r.end = FleetResult::End::setup_error;
    r.why = std::get<std::string>(opened);
    return nullptr;
  };
  std::unique_ptr<transport::Transport> transport = open(result);
  if (!transport) return finish(result);

  Children children;
  // Lockstep ignores the epoch, and real time starts at the fleet's tick 0 after the join (--join).
  const auto epoch_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  Spawner spawner(plan, settings, epoch_ns, children);
  if (auto error = spawner.start_due()) {
    result.end = FleetResult::End::setup_error;
    result.why = *error;
    children.end_all(std::chrono::milliseconds{2000});
    return finish(result);
  }

  fleet::ForeignRunWatch watch(ids_of(plan));
  if (plan.clock == scenario::ClockMode::lockstep) {
    run_lockstep(plan, settings, stop, *transport, children, spawner, watch, started, on_step, on_lost, result);
  } else {
    std::vector<Message> initial;
    if (const auto epoch =
            await_realtime_join(plan, settings, stop, transport, open, children, watch, initial, result, started)) {
      run_realtime_observer(plan, settings, stop, *transport, children, watch, *epoch, initial, on_step, on_lost,
                            result);
    }
  }

  reap(plan, children, result);
  return finish(result);
}

}  // namespace row::cli
