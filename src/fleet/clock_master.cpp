#include "row/fleet/clock_master.hpp"

#include <numeric>

#include "row/fleet/vehicle_runner.hpp"

namespace row::fleet {

ClockMaster::ClockMaster(std::vector<VehicleId> vehicles, Duration step, Step last)
    : vehicles_(vehicles.begin(), vehicles.end()), step_(step), last_(last) {}

void ClockMaster::on_report(const StepReport& r) {
  if (vehicles_.count(r.vehicle) == 0) return;
  auto& word = reports_[r.step];
  word.emplace(r.vehicle, r.samples_written);
  if (r.step > 0 && word.size() == vehicles_.size()) {
    totals_[static_cast<Step>(r.step) - 1] = std::accumulate(
        word.begin(), word.end(), std::uint32_t{0}, [](std::uint32_t sum, const auto& kv) { return sum + kv.second; });
  }
}

std::optional<std::uint32_t> ClockMaster::written_in(Step k) const {
  if (k < 0) return static_cast<std::uint32_t>(vehicles_.size());
  const auto it = totals_.find(k);
  return it == totals_.end() ? std::nullopt : std::optional<std::uint32_t>(it->second);
}

std::optional<ClockTick> ClockMaster::due() {
  if (next_tick_ >= last_) return std::nullopt;
  const std::uint64_t word = static_cast<std::uint64_t>(next_tick_);  // ready (0) before tick 0, k+1 before k+1
  const auto it = reports_.find(word);
  if (it == reports_.end() || it->second.size() < vehicles_.size()) return std::nullopt;
  ClockTick tick;
  tick.step = static_cast<std::uint64_t>(next_tick_);
  tick.time = step_time(next_tick_, step_);
  tick.expected_samples = *written_in(next_tick_ - 1);
  reports_.erase(reports_.begin(), std::next(it));
  ++next_tick_;
  return tick;
}

bool ClockMaster::finished() const noexcept {
  if (next_tick_ < last_) return false;
  const auto it = reports_.find(static_cast<std::uint64_t>(last_));
  return it != reports_.end() && it->second.size() == vehicles_.size();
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
