#pragma once
/// @file
/// @brief Everything a run is judged by, from the steps it produced (in-process or over DDS alike): the referee's
/// verdicts, each merging vehicle's tally and statuses, the vehicles lost; and a scenario's expectations checked
/// against them.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "row/core/referee.hpp"
#include "row/fleet/lockstep.hpp"
#include "row/fleet/step_observer.hpp"
#include "row/scenario/scenario.hpp"

namespace row::fleet {

/// A vehicle the run went on without.
struct LostVehicle {
  VehicleId id;
  Step step = 0;    ///< the first step it did not finish
  std::string why;  ///< "exited: killed by signal 9", "no report within 3000 ms", "crashed", "frozen"
};

class RunJudge {
 public:
  explicit RunJudge(const scenario::Plan& plan);

  /// Feeds step k (-1: the initial states) with every sample written in it. States of a lost vehicle are ignored.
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
  const scenario::Plan& plan() const noexcept { return plan_; }

  /// @return one line for every expectation of the plan the run did not meet (empty: all met).
  std::vector<std::string> unmet() const;

 private:
  const scenario::Plan& plan_;
  Referee referee_;
  RunTally tally_;
  std::vector<MergeStatus> statuses_;
  std::map<VehicleId, VehicleState> final_;
  std::vector<LostVehicle> lost_;
  std::set<VehicleId> told_;  // lost vehicles the referee was told of (their loss step was reached)
};

}  // namespace row::fleet
