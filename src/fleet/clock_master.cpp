#include "row/fleet/clock_master.hpp"

#include <algorithm>

#include "row/fleet/vehicle_runner.hpp"

namespace row::fleet {

ClockMaster::ClockMaster(std::vector<VehicleId> vehicles, Duration step, Step last)
    : vehicles_(vehicles.begin(), vehicles.end()),
      step_(step),
      last_(last),
      initial_(static_cast<std::uint32_t>(vehicles_.size())) {}

bool ClockMaster::complete(std::uint64_t word) const {
  const auto it = reports_.find(word);
  if (it == reports_.end()) return vehicles_.empty();
  return std::all_of(vehicles_.begin(), vehicles_.end(), [&](const VehicleId& v) { return it->second.count(v) > 0; });
}

void ClockMaster::total(std::uint64_t word) {
  if (word == 0 || totals_.count(static_cast<Step>(word) - 1) > 0 || !complete(word)) return;
  const auto it = reports_.find(word);
  std::uint32_t sum = 0;
  if (it != reports_.end()) {
    for (const auto& [v, n] : it->second) sum += n;
  }
  totals_[static_cast<Step>(word) - 1] = sum;
}

void ClockMaster::on_report(const StepReport& r) {
  if (vehicles_.count(r.vehicle) == 0) return;
  reports_[r.step].emplace(r.vehicle, r.samples_written);
  total(r.step);
}

void ClockMaster::drop(const VehicleId& vehicle) {
  if (vehicles_.erase(vehicle) == 0) return;
  for (const auto& [word, reports] : reports_) total(word);
  // The awaited step may be complete now even if nobody reported it since.
  total(static_cast<std::uint64_t>(next_tick_));
}

std::optional<std::uint32_t> ClockMaster::written_in(Step k) const {
  if (k < 0) return initial_;
  const auto it = totals_.find(k);
  return it == totals_.end() ? std::nullopt : std::optional<std::uint32_t>(it->second);
}

std::optional<ClockTick> ClockMaster::due() {
  if (next_tick_ >= last_) return std::nullopt;
  const std::uint64_t word = static_cast<std::uint64_t>(next_tick_);  // ready (0) before tick 0, k+1 before k+1
  if (!complete(word)) return std::nullopt;
  ClockTick tick;
  tick.step = static_cast<std::uint64_t>(next_tick_);
  tick.time = step_time(next_tick_, step_);
  tick.expected_samples = *written_in(next_tick_ - 1);
  reports_.erase(reports_.begin(), reports_.upper_bound(word));
  ++next_tick_;
  return tick;
}

bool ClockMaster::finished() const noexcept {
  return next_tick_ >= last_ && complete(static_cast<std::uint64_t>(last_));
}

std::vector<VehicleId> ClockMaster::missing() const {
  const std::uint64_t word = static_cast<std::uint64_t>(next_tick_);
  const auto it = reports_.find(word);
  std::vector<VehicleId> out;
  for (const auto& v : vehicles_) {
    if (it == reports_.end() || it->second.count(v) == 0) out.push_back(v);
  }
  return out;
}

}  // namespace row::fleet
