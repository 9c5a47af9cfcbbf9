// The fault agent interface's defaults (behave normally) and the names of the fault kinds.
#include "row/vehicle/fault_agent.hpp"

namespace row {

void FaultAgent::hear(Time, const VehicleState&, const Perception&, const std::vector<Message>&) {}
double FaultAgent::acceleration(Time, const VehicleState&, double chosen) { return chosen; }
std::optional<LaneIndex> FaultAgent::lane_change(Time, const VehicleState&) { return std::nullopt; }
void FaultAgent::filter(Time, const VehicleState&, std::vector<Message>&) {}
void FaultAgent::stance(Time, VehicleState&) {}
std::vector<Message> FaultAgent::raw_extras(Time, const VehicleState&) { return {}; }

const char* to_string(FaultKind k) noexcept {
  switch (k) {
    case FaultKind::none: return "none";
    case FaultKind::accelerate_after_consent: return "accelerate_after_consent";
    case FaultKind::close_in_early: return "close_in_early";
    case FaultKind::merge_without_negotiation: return "merge_without_negotiation";
    case FaultKind::silent: return "silent";
    case FaultKind::late_answers: return "late_answers";
    case FaultKind::contradictory_answers: return "contradictory_answers";
    case FaultKind::impersonate: return "impersonate";
    case FaultKind::malformed_samples: return "malformed_samples";
    case FaultKind::crash: return "crash";
    case FaultKind::freeze: return "freeze";
    case FaultKind::merge_before_answer: return "merge_before_answer";
  }
  return "unknown";
}

std::optional<FaultKind> fault_kind_from(std::string_view name) noexcept {
  for (int k = 0; k <= static_cast<int>(last_fault_kind); ++k) {
    if (name == to_string(static_cast<FaultKind>(k))) return static_cast<FaultKind>(k);
  }
  return std::nullopt;
}

}  // namespace row
