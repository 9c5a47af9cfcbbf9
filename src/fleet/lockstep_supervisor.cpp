#include "row/fleet/lockstep_supervisor.hpp"

#include <algorithm>

namespace row::fleet {
namespace {

std::string ms_text(Duration d) {
  return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(d).count()) + " ms";
}

}  // namespace

std::string id_list(const std::vector<VehicleId>& ids, std::size_t most) {
  std::string out;
  for (std::size_t i = 0; i < ids.size() && i < most; ++i) out += (i ? ", " : "") + ids[i];
  if (ids.size() > most) out += ", ... (" + std::to_string(ids.size()) + " in all)";
  return out;
}

LockstepSupervisor::LockstepSupervisor(std::vector<VehicleId> vehicles, Duration step, Step last,
                                       SupervisorBounds bounds, Duration now)
    : master_(std::move(vehicles), step, last),
      observer_(step),
      last_(last),
      bounds_(bounds),
      awaited_(master_.awaited()),
      awaited_since_(now) {}

void LockstepSupervisor::on_report(const StepReport& report) { master_.on_report(report); }

std::size_t LockstepSupervisor::release(const std::function<void(Step, const std::vector<Message>&)>& on_step) {
  return observer_.release(master_, on_step);
}

std::vector<ClockTick> LockstepSupervisor::due_ticks(Duration now) {
  std::vector<ClockTick> ticks;
  for (;;) {
    const Step next = master_.awaited() + 1;
    if (observer_.released_through() < std::max<Step>(-1, next - 3)) break;
    const auto tick = master_.due();
    if (!tick) break;
    ticks.push_back(*tick);
  }
  note_awaited(now);
  return ticks;
}

void LockstepSupervisor::note_awaited(Duration now) {
  if (master_.awaited() == awaited_) return;
  awaited_ = master_.awaited();
  awaited_since_ = now;
}

DeadlineVerdict LockstepSupervisor::on_deadline(Duration now) {
  note_awaited(now);
  DeadlineVerdict verdict;
  const auto missing = master_.missing();
  if (awaited_ >= 0 && !missing.empty() && missing.size() < master_.vehicles().size() &&
      now - awaited_since_ > bounds_.loss) {
    for (const auto& id : missing)
      verdict.lost.push_back(lose({id, awaited_, "no report within " + ms_text(bounds_.loss)}));
    awaited_since_ = now;
    return verdict;
  }
  const Duration bound = awaited_ < 0 ? bounds_.startup : bounds_.step;
  if (now - awaited_since_ > bound) {
    verdict.stalled = (awaited_ < 0 ? std::string("start-up: not ready within ")
                                    : "step " + std::to_string(awaited_) + ": no report within ") +
                      ms_text(bound) + " from " + id_list(missing);
  }
  return verdict;
}

std::optional<LostVehicle> LockstepSupervisor::on_exit(const VehicleId& vehicle, const std::string& why) {
  if (awaited_ < 0 || master_.vehicles().count(vehicle) == 0 || master_.vehicles().size() <= 1) return std::nullopt;
  return lose({vehicle, awaited_, "exited: " + why});
}

LostVehicle LockstepSupervisor::lose(LostVehicle l) {
  // A vehicle that left after reporting the awaited step had its samples of that step counted: it left the run
  // from the next one.
  const auto missing = master_.missing();
  if (std::find(missing.begin(), missing.end(), l.id) == missing.end()) ++l.step;
  master_.drop(l.id);
  observer_.drop(l.id, l.step);
  lost_.push_back(l);
  return l;
}

Duration LockstepSupervisor::next_deadline() const {
  const Duration stall = awaited_since_ + (awaited_ < 0 ? bounds_.startup : bounds_.step);
  return awaited_ < 0 ? stall : std::min(stall, awaited_since_ + bounds_.loss);
}

}  // namespace row::fleet
