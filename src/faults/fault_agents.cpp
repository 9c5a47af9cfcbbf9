// The factory of the fault-injection agents: one agent per FaultKind.
#include "row/faults/fault_agents.hpp"

#include "agents.hpp"

namespace row {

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
