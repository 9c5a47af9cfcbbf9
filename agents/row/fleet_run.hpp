#pragma once
// row fleet's run: start the vehicle processes, drive the lockstep clock, observe, supervise, end everything.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "row/fleet/clock_master.hpp"
#include "row/fleet/inproc_run.hpp"
#include "row/fleet/run_judge.hpp"
#include "row/fleet/step_observer.hpp"
#include "row/scenario/scenario.hpp"
#include "row/vehicle/referee.hpp"

namespace row::cli {

struct FleetSettings {
  std::vector<std::string> vehicle_args;           ///< scenario flags handed to every `row vehicle`
  std::string self_exe;                            ///< path of the row binary
  std::chrono::milliseconds startup_bound{15000};  ///< every vehicle ready within this
  std::chrono::milliseconds step_bound{10000};     ///< every report of a step within this
  bool progress = true;
  bool spawn = true;                   ///< false: the vehicles are started elsewhere (containers, hosts)
  std::string vendor_config;           ///< the fleet participant's vendor XML; empty: loopback only
  std::optional<std::string> secure;   ///< --secure DIR: DDS Security, the fleet's identity "fleet"
  std::optional<std::string> network;  ///< --network SPEC for the fleet's participant; none: loopback
  /// --hosts: the indices into Plan::vehicles this host starts (the clock master still waits for every vehicle);
  /// nullopt: all of them.
  std::optional<std::vector<std::size_t>> own_vehicles;
  /// A vehicle whose report of a step has not come within this, while others' did, is lost: the run goes on
  /// without it. (When nobody reports, the run has stalled: step_bound.)
  std::chrono::milliseconds loss_bound{5000};
  /// Lockstep: wall time between starting two vehicles of this host; zero starts them all at once. A large fleet
  /// started at once floods every participant with the discovery of all the others at the same moment
  /// (docs/deployment.md, "Measured"); started a few at a time, each newcomer joins participants that are idle
  /// enough to answer it. Real-time runs start every vehicle at once (they share an epoch).
  std::chrono::milliseconds spawn_interval{0};
};

struct FleetResult {
  enum class End { completed, vehicle_failed, stalled, interrupted, setup_error } end = End::completed;
  std::string why;                         ///< for every end but completed
  std::vector<std::string> vehicle_exits;  ///< one line per vehicle process that did not exit 0
  /// The run time at which each of vehicle_exits was seen (same order; run_part leaves it empty): lockstep, the
  /// time of the step the clock waited for; real time, the wall clock's run time; after the run, its end.
  std::vector<Time> vehicle_exit_times;
  std::vector<fleet::LostVehicle> lost;  ///< vehicles the run went on without
  fleet::Step steps = 0;                 ///< steps completed
  std::optional<double> ready_s;         ///< lockstep: wall s from the start until every vehicle was ready
  /// Lockstep: the vehicle ids heard that the scenario does not have (fleet::ForeignIds); their samples are no part
  /// of any step (they are counted in no step's total). Real time hands them to the steps (RunJudge names them).
  std::vector<VehicleId> foreign;
  double wall_s = 0.0;
};

/// @brief One host's share of a fleet split over hosts (`row fleet --hosts FILE --part K`, K > 0): starts the
/// vehicles of settings.own_vehicles and supervises them until they exit (after the clock master's closing tick, or
/// when they lose the clock), with no clock master, referee or recorder of its own. Once one has exited, the others
/// must follow within the vehicles' wait bound plus 5 s, or they are ended. Every child is reaped before this
/// returns. @return completed when every vehicle exited 0, 10 or 11; vehicle_failed (with their exits) otherwise.
FleetResult run_part(const scenario::Plan& plan, const FleetSettings& settings, const std::atomic<bool>& stop);

/// Told of each vehicle the run goes on without, the moment it is dropped.
using LossSink = std::function<void(const fleet::LostVehicle&)>;

/// @brief Runs `plan` as a fleet of processes (or in-process for vendor "inproc"), calling `on_step` for each
/// completed step. Every child is ended and reaped before this returns, on every path.
///
/// A lost vehicle (lockstep: no report within the loss bound, or its process exited mid-run; in-process: no state
/// in a step, its fault agent crashed or froze it) is told to `on_lost` before any step from its loss step on is
/// given to `on_step`, and from that step on no sample of it reaches `on_step`: not a late one, nor one a dropped
/// but still running vehicle writes (a vehicle of this host dropped for silence is killed at once). It does not
/// come back (docs/deployment.md).
FleetResult run_fleet(const scenario::Plan& plan, const FleetSettings& settings, const std::atomic<bool>& stop,
                      const fleet::StepSink& on_step, const LossSink& on_lost = {});

}  // namespace row::cli
