#pragma once
/// @file
/// @brief Everything a run is judged by, from the steps it produced (in-process or over DDS alike): the referee's
/// verdicts, each merging vehicle's tally and statuses, the vehicles lost; and a scenario's expectations checked
/// against them.
///
/// The judge goes by what the scenario's vehicles did (their states), not by what a message claims: a lane change
/// is completed when the vehicle's states show it in its target lane; a status that contradicts the states, or a
/// message in the name of a vehicle the scenario does not have, is listed and is no part of the verdicts. Without
/// DDS Security any participant on the domain can write in any vehicle's name (docs/fleet.md, "What a run without
/// --secure trusts").

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "row/fleet/lockstep.hpp"
#include "row/fleet/step_observer.hpp"
#include "row/scenario/scenario.hpp"
#include "row/vehicle/referee.hpp"

namespace row::fleet {

/// A vehicle the run went on without.
struct LostVehicle {
  VehicleId id;
  Step step = 0;    ///< the first step it did not finish
  std::string why;  ///< "exited: killed by signal 9", "no report within 3000 ms", "crashed", "frozen"
};

/// @brief The vehicle ids heard on the domain that the scenario does not have (a phantom vehicle, a participant of
/// another run), each once, in the order first heard. Not thread-safe.
class ForeignIds {
 public:
  explicit ForeignIds(const scenario::Plan& plan);
  /// @return true when the sender of `m` (sender_of) is no vehicle of the scenario; notes it the first time.
  bool foreign(const Message& m);
  const std::vector<VehicleId>& ids() const noexcept { return heard_; }

 private:
  std::set<VehicleId> scenario_;
  std::set<VehicleId> seen_;
  std::vector<VehicleId> heard_;
};

/// A MergeStatus the judge did not take: it contradicts the states of its vehicle, or names no vehicle of the
/// scenario.
struct ContradictedClaim {
  MergeStatus status;
  std::string why;  ///< "its states show lane 1, target 2", "no vehicle of the scenario", "not a merging vehicle"
};

/// A state not judged: its vehicle could not have got there from its state before (a second, forged stream of
/// states under its id, since the fleet cannot tell writers apart without DDS Security).
struct ContradictedState {
  VehicleState state;
  double expected_m = 0.0;  ///< where the vehicle's motion puts it at that stamp
};

/// @return whether `next` lies within what a vehicle at `last` can reach (or come from) in the time between their
/// stamps, accelerating or braking at most at the larger of a_max_accel and a_max_brake: its position within
/// a*dt^2/2 + 1 m of where its speed takes it, its speed within a*dt + 0.5 m/s.
bool follows_motion(const VehicleState& last, const VehicleState& next, const Params& p) noexcept;

class RunJudge {
 public:
  explicit RunJudge(const scenario::Plan& plan);

  /// @brief Feeds step k (-1: the initial states) with every sample written in it. States of a lost vehicle are
  /// ignored; so is every message in the name of a vehicle the scenario does not have (foreign()), and a status
  /// that contradicts the states (contradicted()).
  void add_step(Step k, const std::vector<Message>& messages);
  /// @brief The run went on without `lost.id` from step `lost.step` on. Given before that step is added (as
  /// run_fleet does, the moment it drops a vehicle, while up to a few earlier steps are still to come), the
  /// vehicle's states of the steps before it are judged as usual, and from that step on the referee judges every
  /// lateral move against its last state, moved on at its last speed (Referee::vehicle_lost,
  /// ViolationKind::entered_lost_area); given later, only from the next step added. Its states from that step on
  /// are ignored. A second report of one id keeps the first step and takes the newer reason.
  void add_lost(LostVehicle lost);
  /// @return how many violations entered a lost vehicle's area (ViolationKind::entered_lost_area).
  std::size_t lost_area_entries() const noexcept;

  const Referee& referee() const noexcept { return referee_; }
  const RunTally& tally() const noexcept { return tally_; }
  const std::vector<LostVehicle>& lost() const noexcept { return lost_; }
  const std::vector<MergeStatus>& statuses() const noexcept { return statuses_; }
  /// @return the stamp of the first state of merging vehicle `id` in its target lane with its lateral move
  /// finished: when its lane change completed. nullopt: its states never showed that.
  std::optional<Time> completed_at(const VehicleId& id) const;
  /// The states not judged because they contradict the motion of their vehicle (follows_motion against the
  /// newest state judged; from the initial state, stamp 0, one step of motion whatever the stamp, since a real-time
  /// vehicle that starts late steps on from it at the current step), in the order they came.
  const std::vector<ContradictedState>& contradicted_states() const noexcept { return contradicted_states_; }
  /// The statuses not taken, in the order they came.
  const std::vector<ContradictedClaim>& contradicted() const noexcept { return contradicted_; }
  /// The vehicle ids heard that the scenario does not have.
  const std::vector<VehicleId>& foreign() const noexcept { return foreign_.ids(); }
  const scenario::Plan& plan() const noexcept { return plan_; }

  /// @return one line for every expectation of the plan the run did not meet (empty: all met).
  std::vector<std::string> unmet() const;

 private:
  const scenario::Plan& plan_;
  Referee referee_;
  RunTally tally_;
  std::vector<MergeStatus> statuses_;
  std::map<VehicleId, VehicleState> final_;
  std::map<VehicleId, LaneIndex> targets_;  // merging vehicle -> its target lane
  std::map<VehicleId, Time> completed_;     // merging vehicle -> the stamp of its first state in its target lane
  std::vector<ContradictedClaim> contradicted_;
  std::vector<ContradictedState> contradicted_states_;
  std::map<VehicleId, VehicleState> track_;  // the newest state judged of each vehicle (the first heard anchors it)
  ForeignIds foreign_;
  std::vector<LostVehicle> lost_;
  std::set<VehicleId> told_;  // lost vehicles the referee was told of (their loss step was reached)

  /// @return false when `s` contradicts its vehicle's motion (listed, not judged).
  bool add_state(const VehicleState& s);
  /// @return why `s` is not to be taken, or nullopt.
  std::optional<std::string> contradiction(const MergeStatus& s) const;
};

}  // namespace row::fleet
