#pragma once
/// @file
/// @brief The lockstep clock master: collects StepReports and says when the next tick is due, and with how many
/// samples. Pure logic; the fleet process feeds it and publishes what it returns.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "row/fleet/lockstep.hpp"

namespace row::fleet {

class ClockMaster {
 public:
  /// @param vehicles every vehicle of the run; @param last the number of steps (ticks 0 .. last-1).
  ClockMaster(std::vector<VehicleId> vehicles, Duration step, Step last);

  /// Feeds one report (duplicates and reports of unknown or dropped vehicles are ignored).
  void on_report(const StepReport& report);
  /// The run goes on without `vehicle` (it exited, or stopped reporting): from the awaited step on, nobody waits
  /// for its reports. What it reported before stays counted.
  void drop(const VehicleId& vehicle);
  /// The vehicles still in the run.
  const std::set<VehicleId>& vehicles() const noexcept { return vehicles_; }

  /// @return the next tick when every vehicle has reported the step before it (for tick 0: every vehicle is
  /// ready); each tick is returned once. Its expected_samples is the sum of what the vehicles wrote in that step
  /// (for tick 0, the initial states: one per vehicle).
  std::optional<ClockTick> due();

  /// @return true when every vehicle has reported the last step.
  bool finished() const noexcept;
  /// @return the number of samples all vehicles wrote in step k, once every report of k has come.
  std::optional<std::uint32_t> written_in(Step k) const;
  /// The step whose reports are awaited: -1 while joining.
  Step awaited() const noexcept { return next_tick_ - 1; }
  /// @return the vehicles whose report for the awaited step has not come, in id order.
  std::vector<VehicleId> missing() const;

 private:
  std::set<VehicleId> vehicles_;
  Duration step_;
  Step last_;
  Step next_tick_ = 0;
  // reports[word] = vehicle -> samples written (word 0: ready; word k+1: finished step k)
  std::map<std::uint64_t, std::map<VehicleId, std::uint32_t>> reports_;
  std::map<Step, std::uint32_t> totals_;
  std::uint32_t initial_ = 0;  // initial states: one per vehicle of the run, dropped or not

  bool complete(std::uint64_t word) const;  // every vehicle still in the run has reported `word`
  void total(std::uint64_t word);           // sums a complete word's samples into totals_
};

}  // namespace row::fleet
