// row vehicle: one process is one vehicle of a scenario, stepped by the lockstep clock over DDS.
#include <signal.h>

#include <functional>
#include <iostream>
#include <memory>
#include <thread>
#include <variant>

#include "commands.hpp"
#include "option_checks.hpp"
#include "plan_options.hpp"
#include "row/fleet/lockstep_supervisor.hpp"
#include "row/fleet/vehicle_runner.hpp"
#include "signals.hpp"

namespace row::cli {

namespace {

/// `row vehicle`'s options.
struct VehicleOptions {
  PlanOptions plan;
  std::string id;
  std::optional<std::size_t> index;
  std::string vendor_config;
  int wait_bound_ms = 10000;
  std::optional<std::int64_t> epoch_ns;
  bool join = false;
  double segment_length_m = 0.0;
};

/// The steady clock the runner's wait bounds count on (its epoch does not matter: the bounds use differences only).
fleet::RunClock wait_clock() {
  using namespace std::chrono;
  return fleet::RunClock{
      [] { return duration_cast<Time>(steady_clock::now().time_since_epoch()); },
      [](Time at) {
        std::this_thread::sleep_until(steady_clock::time_point(duration_cast<steady_clock::duration>(at)));
      }};
}

/// The vehicle's participant: loopback unless --network or --vendor-config says otherwise; secure with --secure.
/// @return the transport, or why it could not be opened.
std::variant<std::unique_ptr<transport::Transport>, std::string> open_vehicle_transport(
    const VehicleOptions& options, const scenario::Plan& plan, const scenario::PlannedVehicle& me) {
  transport::BackendConfig config;
  config.segment_length_m = options.segment_length_m;
  // Real time: the newest state supersedes the old, so this vehicle reads states best-effort (no ACKNACKs, no
  // repairs; docs/transport.md). Lockstep needs every state of a step: reliable, the default.
  config.best_effort_state = plan.clock == scenario::ClockMode::realtime;
  config.domain_id = plan.domain_id;
  config.participant_name = me.setup.id;
  config.vendor_config_file = options.vendor_config;
  config.subscriptions = fleet::vehicle_subscriptions();  // all but the step reports, which only the master reads
  if (options.plan.secure) use_security(*options.plan.secure, me.setup.id, config);            // docs/security.md
  if (auto problem = apply_network(options.plan.network, me.vendor, config)) return *problem;  // docs/deployment.md
  auto opened = transport::Transport::open(me.vendor, config);
  if (auto* e = std::get_if<transport::Error>(&opened)) return e->message;
  return std::move(std::get<std::unique_ptr<transport::Transport>>(opened));
}

/// The join of a real-time fleet (`--join`). With DDS Security on Fast DDS 2.9, two participants that start
/// together sometimes never complete their handshake and never hear each other (docs/security.md, "Known issue"):
/// such a vehicle, that has not heard every vehicle within 15 s, starts over with a new participant (`open`),
/// while its wait bound lasts (a vehicle that reported ready never does: a second ready report would look like
/// another run's; the fleet starts its own participant over instead). Every other vehicle joins once.
fleet::VehicleExit join(const VehicleOptions& options, const scenario::PlannedVehicle& me,
                        const std::atomic<bool>& stop, std::chrono::milliseconds wait_bound,
                        const std::unique_ptr<fleet::LockstepVehicle>& runner, const std::function<bool()>& open,
                        std::string& why) {
  const bool may_rejoin = options.plan.secure && me.vendor == "fastdds";
  const auto deadline = std::chrono::steady_clock::now() + wait_bound;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    const auto attempt = may_rejoin ? std::min(left, fleet::secure_fastdds_restart) : left;
    const fleet::VehicleExit result = runner->join_realtime(stop, why, std::max(attempt, std::chrono::milliseconds{1}));
    if (result != fleet::VehicleExit::clock_lost || !may_rejoin || runner->ready() || attempt >= left) {
      return result;
    }
    std::cerr << "row vehicle " << me.setup.id << ": starting over with a new participant: " << why << '\n';
    if (!open()) return fleet::VehicleExit::setup_error;
  }
}

/// One vehicle of `plan` (its index) as this process: its transport opened, then run in lockstep or real time.
/// @return the exit code (fleet::VehicleExit).
int run_vehicle(const VehicleOptions& options, const scenario::Plan& plan, std::size_t index,
                const std::atomic<bool>& stop) {
  int exit_code = static_cast<int>(fleet::VehicleExit::setup_error);
  const auto& me = plan.vehicles[index];
  if (options.segment_length_m > 0.0 && plan.clock != scenario::ClockMode::realtime) {
    std::cerr << "row vehicle: --segment-length needs a real-time scenario (the lockstep clock counts every "
                 "vehicle's samples)\n";
    return exit_code;
  }
  fleet::RunnerOptions runner_options;
  runner_options.wait_bound = std::chrono::milliseconds{options.wait_bound_ms};
  std::unique_ptr<transport::Transport> t;
  std::unique_ptr<fleet::LockstepVehicle> runner;
  auto open = [&] {
    runner.reset();
    t.reset();
    auto opened = open_vehicle_transport(options, plan, me);
    if (const auto* problem = std::get_if<std::string>(&opened)) {
      std::cerr << "row vehicle " << me.setup.id << ": " << *problem << '\n';
      return false;
    }
    t = std::move(std::get<std::unique_ptr<transport::Transport>>(opened));
    runner = std::make_unique<fleet::LockstepVehicle>(plan, index, *t, wait_clock(), runner_options);
    return true;
  };
  if (!open()) return exit_code;
  std::string why;
  fleet::VehicleExit result;
  if (plan.clock == scenario::ClockMode::realtime) {
    using namespace std::chrono;
    if (options.join) {
      result = join(options, me, stop, runner_options.wait_bound, runner, open, why);
      if (result != fleet::VehicleExit::ok) {
        std::cerr << "row vehicle " << me.setup.id << ": " << to_string(result) << ": " << why << '\n';
        exit_code = static_cast<int>(result);
        return exit_code;
      }
    }
    // Joined: run time 0 is the instant tick 0 arrived here (loopback delivers it to every vehicle within ms).
    const system_clock::time_point epoch{duration_cast<system_clock::duration>(nanoseconds{
        options.epoch_ns.value_or(duration_cast<nanoseconds>(system_clock::now().time_since_epoch()).count())})};
    fleet::RunClock clock;
    clock.now = [epoch] { return duration_cast<Time>(system_clock::now() - epoch); };
    clock.sleep_until = [epoch](Time at) {
      std::this_thread::sleep_until(epoch + duration_cast<system_clock::duration>(at));
    };
    result = runner->run_realtime(stop, clock, why);
  } else {
    result = runner->run(stop, why);
  }
  if (result == fleet::VehicleExit::crashed) ::raise(SIGKILL);  // a crash: no goodbye, no flushed history
  const bool lane_change_outcome =
      result == fleet::VehicleExit::merge_not_completed || result == fleet::VehicleExit::merge_aborted;
  if (!why.empty() && !lane_change_outcome)
    std::cerr << "row vehicle " << me.setup.id << ": " << to_string(result) << ": " << why << '\n';
  exit_code = static_cast<int>(result);
  return exit_code;
}

}  // namespace

void add_vehicle(CLI::App& app, Context& context) {
  auto o = std::make_shared<VehicleOptions>();
  CLI::App* cmd =
      app.add_subcommand("vehicle", "Run one vehicle of a scenario as this process (row fleet starts these)");
  o->plan.add_to(*cmd, false);
  cmd->add_option("--id", o->id, "the vehicle's id in the scenario");
  cmd->add_option("--index", o->index, "the vehicle's position in the scenario's vehicle list (instead of --id)")
      ->transform(unsigned_decimal());
  cmd->add_option("--vendor-config", o->vendor_config, "a vendor XML file of your own (default: loopback only)");
  cmd->add_option("--wait-bound", o->wait_bound_ms,
                  "longest wait for the clock, ms (at most 2 days: `row fleet` passes the larger of --step-bound + "
                  "--loss-bound and --startup-bound)")
      ->capture_default_str()
      ->transform(integer_in(1, 172800000));
  cmd->add_option("--epoch-ns", o->epoch_ns,
                  "real-time scenarios: the wall-clock instant (ns since 1970, CLOCK_REALTIME) of run time 0; "
                  "default: now")
      ->transform(integer_in(0, INT64_MAX));
  cmd->add_flag("--join", o->join,
                "real-time scenarios: join as in lockstep first (hear every vehicle's initial state, report ready) and "
                "start run time 0 at the fleet's tick 0; row fleet passes it (docs/fleet.md)")
      ->excludes("--epoch-ns");
  cmd->add_option("--segment-length", o->segment_length_m,
                  "real-time scenarios: road-segment partitions of the vehicle_state topic, m (the vehicle reads only "
                  "its own and the adjacent segments; docs/transport.md); 0: off. The lockstep clock counts every "
                  "vehicle's samples and refuses it; a fleet's recorder and referee read the default partition and "
                  "then do not see this vehicle's state")
      ->capture_default_str()
      ->check(finite_in(0.0, 100000.0));
  cmd->footer(
      "Exit codes: 0 ok (a merging vehicle reached its target lane), 2 usage or setup error, 3 clock lost, "
      "4 interrupted, 10 merge not completed, 11 merge aborted.");
  cmd->callback([o, &context] {
    const auto& stop = install_stop_handlers();
    context.exit_code = static_cast<int>(fleet::VehicleExit::setup_error);
    const auto plan = o->plan.load("row vehicle");
    if (!plan) return;
    std::size_t index = plan->vehicles.size();
    if (o->index) {
      index = *o->index;
    } else {
      for (std::size_t i = 0; i < plan->vehicles.size(); ++i) {
        if (plan->vehicles[i].setup.id == o->id) index = i;
      }
    }
    if (index >= plan->vehicles.size()) {
      std::cerr << "row vehicle: no vehicle '" << o->id << "' (or index) in the scenario\n";
      return;
    }
    context.exit_code = run_vehicle(*o, *plan, index, stop);
  });
}

}  // namespace row::cli
