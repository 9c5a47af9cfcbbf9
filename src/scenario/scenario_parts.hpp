#pragma once
// The parts of a scenario beyond its vehicles: fault agents, channel faults, expectations (scenario_parts.cpp).
#include <optional>
#include <string>

#include "row/scenario.pb.h"
#include "row/scenario/scenario.hpp"

namespace row::scenario::detail {

/// @return a problem with `in`, or fills `out`.
std::optional<std::string> fault_of(const pb::Fault& in, const Params& p, FaultSetup& out);
/// @return a problem with the i-th block, or fills `out`.
std::optional<std::string> channel_fault_of(const pb::ChannelFault& in, ChannelFaults& out);
Expectations expectations_of(const pb::Expect& in);
/// @return every vehicle id the expectations name that `plan` does not have.
std::vector<std::string> unknown_ids(const Expectations& e, const Plan& plan);

}  // namespace row::scenario::detail
