#pragma once
/// @file
/// @brief A plan run in-process: the same Vehicle objects, the same lockstep semantics, no processes. It produces
/// the same steps, message for message, as a lockstep fleet over DDS.

#include <functional>
#include <vector>

#include "row/fleet/lockstep.hpp"
#include "row/fleet/run_judge.hpp"
#include "row/scenario/scenario.hpp"

namespace row::fleet {

/// Called once per step (-1 for the initial states, then 0 .. last-1) with every sample written in it, in
/// canonical order.
using StepSink = std::function<void(Step, const std::vector<Message>&)>;

/// @brief Runs `plan` to its end in the in-process world. Deterministic.
/// @return the vehicles their fault agents crashed or froze, with the step they stopped at (as a fleet loses them).
std::vector<LostVehicle> run_inproc(const scenario::Plan& plan, const StepSink& sink);

}  // namespace row::fleet
