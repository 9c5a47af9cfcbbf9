#pragma once
/// @file
/// @brief The fault-injection agents (docs/faults.md), built from a vehicle's FaultSetup. A runner builds the agent
/// of each vehicle here and hands it to the Vehicle (row/vehicle/vehicle.hpp), which reaches it only through the
/// FaultAgent interface (row/vehicle/fault_agent.hpp).

#include <memory>

#include "row/model/params.hpp"
#include "row/vehicle/fault_agent.hpp"

namespace row {

/// @return the agent for `setup`, or null for FaultKind::none. `params` gives the feedback window.
std::unique_ptr<FaultAgent> make_fault_agent(const FaultSetup& setup, const VehicleId& self, const Params& params);

}  // namespace row
