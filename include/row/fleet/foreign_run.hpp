#pragma once
/// @file
/// @brief Notices that another run shares this run's DDS domain: a second fleet's clock master, or vehicles that
/// are not this fleet's.
///
/// Two fleets on one domain hear each other: their vehicles' states, ready reports and ticks mix. The clock master
/// of a run (row fleet) reads every clock tick and step report on its domain; the signs of another run are:
///   - any clock tick: a participant never hears its own samples (both adapters ignore them), and the fleet is the
///     only master of its run, so every tick it reads is another master's;
///   - a report from a vehicle that is not in the scenario;
///   - a second report of the same step from the same vehicle (a vehicle reports each step once);
///   - a report of a step past "ready" before this run's first tick (nobody of this run can have stepped);
///   - a "ready" report after this run's first tick (every vehicle of this run was ready before it);
///   - an initial state long after the join (a vehicle writes its initial state only at the join).
/// No I/O, no clock; not thread-safe (the fleet's loop owns it).
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "row/protocol/messages.hpp"

namespace row::fleet {

class ForeignRunWatch {
 public:
  /// @param vehicles the ids of this run's vehicles.
  explicit ForeignRunWatch(std::set<VehicleId> vehicles) : vehicles_(std::move(vehicles)) {}

  /// A clock tick the fleet read (always another master's).
  void on_tick(const ClockTick& tick);
  /// A step report the fleet read.
  void on_report(const StepReport& report);
  /// An initial state (stamp 0) of `vehicle` that came when this run had every initial state long since: the
  /// fleet decides when that is (lockstep: after tick 0, which waits for every initial state; real time: a while
  /// after the start, when the joins' last copies have landed).
  void on_late_initial_state(const VehicleId& vehicle);
  /// This run's first tick is out (lockstep tick 0, real time the start of the run).
  void started() noexcept { started_ = true; }

  /// @return the first sign of another run, as a sentence, or std::nullopt when there was none.
  const std::optional<std::string>& sign() const noexcept { return sign_; }

 private:
  void note(std::string why);
  std::set<VehicleId> vehicles_;
  std::set<std::pair<VehicleId, std::uint64_t>> reported_;
  bool started_ = false;
  std::optional<std::string> sign_;
};

}  // namespace row::fleet
