// The agent interface's defaults (behave normally), the kinds' names, and the factory.
#include "row/faults/fault_agent.hpp"

#include "agents.hpp"

namespace row {

void FaultAgent::hear(Time, const VehicleState&, const Perception&, const std::vector<Message>&) {}
double FaultAgent::acceleration(Time, const VehicleState&, double chosen) { return chosen; }
std::optional<LaneIndex> FaultAgent::lane_change(Time, const VehicleState&) { return std::nullopt; }
void FaultAgent::filter(Time, const VehicleState&, std::vector<Message>&) {}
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

std::unique_ptr<FaultAgent> make_fault_agent(const FaultSetup& setup, const VehicleId& self, const Params& params) {
  using namespace faults;
  switch (setup.kind) {
    case FaultKind::none: return nullptr;
    case FaultKind::accelerate_after_consent: return std::make_unique<AccelerateAfterConsent>(setup, params);
    case FaultKind::close_in_early: return std::make_unique<CloseInEarly>(setup, params);
    case FaultKind::merge_without_negotiation: return std::make_unique<MergeWithoutNegotiation>(setup);
    case FaultKind::silent: return std::make_unique<Silent>();
    case FaultKind::late_answers: return std::make_unique<LateAnswers>(setup, params);
    case FaultKind::contradictory_answers: return std::make_unique<ContradictoryAnswers>();
    case FaultKind::impersonate: return std::make_unique<Impersonate>(setup, self);
    case FaultKind::malformed_samples: return std::make_unique<MalformedSamples>(self);
    case FaultKind::crash: return std::make_unique<CrashOrFreeze>(setup, self, Liveness::crashed);
    case FaultKind::freeze: return std::make_unique<CrashOrFreeze>(setup, self, Liveness::frozen);
    case FaultKind::merge_before_answer: return std::make_unique<MergeBeforeAnswer>(setup);
  }
  return nullptr;
}

}  // namespace row
