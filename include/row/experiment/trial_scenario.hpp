#pragma once
/// @file
/// @brief One trial of an experiment as a scenario file (idl/row/scenario.proto, text format): every vehicle placed
/// with its exact position, speed and responder, and the seed of its own random stream, so that `row fleet` runs
/// exactly the in-process world of that trial (the same Vehicle objects, the same draws) over DDS.

#include <cstdint>
#include <string>

#include "row/sim/merge_trial.hpp"

namespace row::experiment {

/// @brief The scenario text of the trial `run_merge_trial(setup, seed)` runs. Lockstep, vendor cyclonedds, until
/// the trial's time cap, the step of the trial; every parameter written out; doubles with 17 significant digits
/// (they read back bit for bit).
/// @param name the scenario's name (a trace file name is built from it).
std::string trial_scenario_text(const sim::MergeTrialSetup& setup, std::uint64_t seed, const std::string& name);

}  // namespace row::experiment
