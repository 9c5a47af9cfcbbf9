#pragma once
/// @file
/// @brief What a lockstep fleet decides, without I/O and without a clock: the clock master (ClockMaster), the
/// recorder's view of the steps (StepObserver), and the bounds that end a wait: a vehicle silent for the loss
/// bound while others reported is lost, nobody reporting for the start-up or step bound stalls the run, a vehicle
/// that exits mid-run is lost (or fails a run of one). The fleet process reads its transport and its children,
/// feeds what it read here with the time it read it at, and carries out what comes back: it publishes the ticks,
/// ends the lost vehicles' processes, reports a stall (agents/row/fleet_run.cpp).
///
/// Time is a duration since any fixed instant the caller chooses (the fleet uses the steady clock's since its
/// start), the same for every call.
///
/// @code
///   LockstepSupervisor run(plan, bounds, elapsed());
///   // for every sample read:  report -> run.on_report(r); state or message -> run.on_sample(m)
///   run.release(on_step);
///   for (const ClockTick& tick : run.due_ticks(elapsed())) transport.publish(tick, tick.time);
///   const auto verdict = run.on_deadline(elapsed());   // lost vehicles to end, or a stall
///   for (const auto& exit : children.poll()) run.on_exit(exit.name, exit.describe(), elapsed());
/// @endcode

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "row/fleet/clock_master.hpp"
#include "row/fleet/run_judge.hpp"
#include "row/fleet/step_observer.hpp"

namespace row::fleet {

/// How long a secure Fast DDS participant tries to join before it starts over with a new one (docs/security.md,
/// "Known issue"): row vehicle for a vehicle that has not heard everyone, row fleet when not everyone is ready.
inline constexpr std::chrono::milliseconds secure_fastdds_restart{15000};

/// @return "a, b, c": at most `most` ids, then how many in all.
std::string id_list(const std::vector<VehicleId>& ids, std::size_t most = 8);

/// The waits of a lockstep run (docs/fleet.md, "Processes and their ends").
struct SupervisorBounds {
  Duration startup{std::chrono::seconds{20}};  ///< every vehicle ready (the join) within this
  Duration step{std::chrono::seconds{10}};     ///< some vehicle reports the awaited step within this
  Duration loss{std::chrono::seconds{5}};      ///< a vehicle silent this long while others reported is lost
};

/// What the supervisor says at a deadline: vehicles it lost (their processes are to be ended), or a stall.
struct DeadlineVerdict {
  std::vector<LostVehicle> lost;
  std::optional<std::string> stalled;  ///< "start-up: not ready within 20000 ms from b, c", "step 7: no report ..."
};

class LockstepSupervisor {
 public:
  /// @param vehicles every vehicle of the run; @param last the number of steps; @param now the time of the start.
  LockstepSupervisor(std::vector<VehicleId> vehicles, Duration step, Step last, SupervisorBounds bounds, Duration now);

  /// A step report read from the transport (the awaited step moves only when a tick is due).
  void on_report(const StepReport& report);
  /// A state or negotiation message read from the transport (filed under its step for release).
  void on_sample(const Message& m) { observer_.add(m); }
  /// Releases, in order, every step whose samples have all arrived. @return the number released.
  std::size_t release(const std::function<void(Step, const std::vector<Message>&)>& on_step);
  /// @brief The ticks to publish now, in order. Tick k is due once every vehicle reported step k-1 and the recorder
  /// holds every sample up to step k-3 (a writer keeps only a few samples of an instance: the clock must not run
  /// ahead of what the recorder has).
  std::vector<ClockTick> due_ticks(Duration now);
  /// @brief The bounds at `now`: the vehicles missing from the awaited step while others reported, for longer
  /// than the loss bound, are lost (and dropped from the run); nobody reporting for the start-up or step bound is
  /// a stall (nobody is lost then: the fleet or the host stalled).
  DeadlineVerdict on_deadline(Duration now);
  /// @brief A vehicle process ended before the run's end (`why`: how). During the run, with others left, it is lost
  /// and the run goes on; before tick 0, or as the last vehicle, the run fails. @return the loss, or nullopt for a
  /// failed run (or a vehicle not in the run).
  std::optional<LostVehicle> on_exit(const VehicleId& vehicle, const std::string& why);
  /// @brief The vehicle is lost for a reason of the caller's (e.g. a foreign run ended it). @return the loss as
  /// recorded: its step is the first step it did not finish.
  LostVehicle lose(LostVehicle l);

  /// The earliest time at which on_deadline may say something new.
  Duration next_deadline() const;
  /// Every vehicle has reported the last step, and every step is released.
  bool finished() const noexcept { return master_.finished() && observer_.released_through() >= last_ - 1; }
  /// The step whose reports are awaited: -1 while joining.
  Step awaited() const noexcept { return master_.awaited(); }
  Step released_through() const noexcept { return observer_.released_through(); }
  const std::vector<LostVehicle>& lost() const noexcept { return lost_; }
  const ClockMaster& master() const noexcept { return master_; }

 private:
  void note_awaited(Duration now);

  ClockMaster master_;
  StepObserver observer_;
  Step last_;
  SupervisorBounds bounds_;
  Step awaited_;
  Duration awaited_since_;
  std::vector<LostVehicle> lost_;
};

}  // namespace row::fleet
