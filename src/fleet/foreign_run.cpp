#include "row/fleet/foreign_run.hpp"

#include "row/fleet/vehicle_runner.hpp"

namespace row::fleet {

void ForeignRunWatch::note(std::string why) {
  if (!sign_) sign_ = std::move(why);
}

void ForeignRunWatch::on_tick(const ClockTick& tick) {
  note("a clock tick (step " + std::to_string(tick.step) + ") from another clock master");
}

void ForeignRunWatch::on_late_initial_state(const VehicleId& vehicle) {
  note("an initial state of " + vehicle + " after this run started");
}

void ForeignRunWatch::on_report(const StepReport& report) {
  const std::string step = std::to_string(report.step);
  if (vehicles_.count(report.vehicle) == 0) {
    note("a report from '" + report.vehicle + "', which is no vehicle of this scenario");
  } else if (!reported_.insert({report.vehicle, report.step}).second) {
    note("a second report of step " + step + " from " + report.vehicle);
  } else if (!started_ && report.step != ready_report) {
    note("a report of step " + step + " from " + report.vehicle + " before this run started");
  } else if (started_ && report.step == ready_report) {
    note("a ready report from " + report.vehicle + " after this run started");
  }
}

}  // namespace row::fleet
