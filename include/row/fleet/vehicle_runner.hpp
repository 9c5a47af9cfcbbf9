#pragma once
/// @file
/// @brief What a `row vehicle` process runs: one Vehicle of a plan, stepped by the lockstep clock over a Transport.

#include <atomic>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "row/fleet/lockstep.hpp"
#include "row/host/vehicle_host.hpp"
#include "row/scenario/scenario.hpp"
#include "row/transport/transport.hpp"

namespace row::fleet {

/// How a vehicle process ended; its exit code.
enum class VehicleExit : int {
  ok = 0,                    ///< ran to the end (a merging vehicle: and reached its target lane)
  setup_error = 2,           ///< bad arguments, scenario, or the transport could not be opened
  clock_lost = 3,            ///< no tick, or not all of a step's samples, within the wait bound
  interrupted = 4,           ///< SIGINT / SIGTERM
  merge_not_completed = 10,  ///< a merging vehicle that ran to the end without reaching its target lane
  merge_aborted = 11,        ///< a merging vehicle that gave up
  /// Crashed by its fault agent: never an exit code. The executable carries it out (row vehicle raises SIGKILL:
  /// a crash says no goodbye and flushes no history); a runner in a test's thread sees it returned.
  crashed = 137,
};
const char* to_string(VehicleExit e) noexcept;

/// The report word of StepReport.step: 0 means "ready" (joined, heard every other vehicle's initial state); k+1
/// means "finished step k".
constexpr std::uint64_t ready_report = 0;

/// @return the topics a vehicle process reads (BackendConfig::subscriptions): every topic but step_report. Only the
/// clock master reads the reports; a vehicle that subscribed would receive, acknowledge and drop the N-1 others'
/// reports of every step (docs/performance.md, "Lockstep speed"). Allocates.
std::vector<Topic> vehicle_subscriptions();

struct RunnerOptions {
  std::chrono::milliseconds wait_bound{10000};  ///< longest wait for a tick or for a step's samples (wall clock)
};

/// A wall clock, injected so the runner reads no clock itself: `now` gives a time, `sleep_until` blocks until one.
/// The clock a real-time run steps by has the run's epoch (0 at the run's start, the same in every process); the
/// clock the wait bounds count on may have any epoch (only differences are used).
struct RunClock {
  std::function<Time()> now;
  std::function<void(Time)> sleep_until;
};

class LockstepVehicle {
 public:
  /// @param index this vehicle's position in plan.vehicles.
  /// @param wall the clock the wait bounds count on (a steady clock in `row vehicle`; any epoch).
  LockstepVehicle(const scenario::Plan& plan, std::size_t index, transport::Transport& transport, RunClock wall,
                  RunnerOptions options = {});

  /// @brief Joins, then steps at every tick until the plan's last step or a failure, then waits (bounded) for the
  /// master's closing tick, ClockTick{step = last}.
  /// @param stop set by a signal handler: the run ends with `interrupted` at the next wait.
  /// @param why receives a one-line explanation when the result is not ok.
  VehicleExit run(const std::atomic<bool>& stop, std::string& why);

  /// @brief Real time: steps at every multiple of the plan's step on `clock`, on whatever has arrived by then (no
  /// clock master, no waiting for peers). Messages are stamped with the step's time, as in lockstep.
  VehicleExit run_realtime(const std::atomic<bool>& stop, const RunClock& clock, std::string& why);

  /// @brief Real time under a fleet (`row vehicle --join`): the lockstep join before the clock starts. Writes the
  /// initial state (stamp 0) every 100 ms (real-time state readers are best effort and get no history), reports
  /// ready (StepReport{step: ready_report}) once it holds the initial state of every other vehicle, and returns
  /// when the fleet's tick 0 arrives: run time 0 is then, and every vehicle has heard every other before any
  /// decides anything. Each wait is bounded by the wait bound.
  /// @return ok (joined: call run_realtime with a clock whose 0 is now), clock_lost (why says which wait ran out)
  ///         or interrupted.
  VehicleExit join_realtime(const std::atomic<bool>& stop, std::string& why) {
    return join_realtime(stop, why, options_.wait_bound);
  }
  /// The same, with `bound` in place of the wait bound until this vehicle is ready: clock_lost when it has not heard
  /// every vehicle within `bound` (ready() is false then, and a runner may start over with a new participant, as
  /// row vehicle does); once ready, it waits for tick 0 up to the wait bound.
  VehicleExit join_realtime(const std::atomic<bool>& stop, std::string& why, std::chrono::milliseconds bound);
  /// Whether the join reported ready (StepReport step 0).
  bool ready() const noexcept { return ready_; }

  const Vehicle& vehicle() const noexcept { return host_.vehicle(); }

 private:
  bool pump(const std::atomic<bool>& stop);  // waits for and files incoming samples; false on stop
  /// Steps the vehicle at `now` on what it heard and writes what it sends. @return false: it stopped living.
  bool step_and_write(Time now);
  /// A real-time state older than the one perceived of its sender (a late copy): not heard.
  bool older_than_known(const VehicleState& s) const;
  /// The fault agent crashed or froze the vehicle. @return crashed, or for a freeze the exit once the run is over.
  VehicleExit stop_living(const std::atomic<bool>& stop, std::string& why);
  VehicleExit outcome() const;
  /// "heard 2 of 3 vehicles (not l1)": the initial states held while joining.
  std::string join_missing() const;
  void publish(const Message& m, Time now);

  const scenario::Plan& plan_;
  std::size_t index_;
  transport::Transport& transport_;
  RunnerOptions options_;
  RunClock wall_;
  VehicleHost host_;  // the vehicle, its fault agent, its perception and the scenario's channel at this seam
  StepInbox inbox_;
  std::optional<ClockTick> latest_tick_;
  std::uint32_t written_ = 0;  // samples written in the current step
  bool joined_ = false;        // join_realtime completed: every peer holds the initial state
  bool ready_ = false;         // join_realtime reported ready
  std::vector<transport::Incoming> scratch_;
  std::set<VehicleId> scenario_ids_;  // lockstep counts only their samples (a foreign one would complete a step early)
};

}  // namespace row::fleet
