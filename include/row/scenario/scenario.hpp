#pragma once
/// @file
/// @brief Scenarios: Protobuf text files (schema idl/row/scenario.proto) turned into the vehicles of a run.
///
/// Loading is pure apart from reading the file: the same file gives the same vehicles, in the same order, with the
/// same per-vehicle random streams, in `row fleet`, in every `row vehicle` process and in the in-process world.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "row/model/params.hpp"
#include "row/protocol/channel_faults.hpp"
#include "row/vehicle/vehicle.hpp"

namespace row::scenario {

enum class ClockMode : std::uint8_t { lockstep = 0, realtime = 1 };

/// One vehicle of a run, with the vendor its process uses and the seed of its own random stream.
struct PlannedVehicle {
  VehicleSetup setup;
  std::string vendor;
  std::uint64_t seed = 0;
};

/// What a run must show (a scenario's `expect { }`); fleet/run_judge.hpp checks it.
struct BlameExpectation {
  VehicleId vehicle;
  VehicleId against;  ///< empty: anyone
  std::string kind;   ///< a ViolationKind name; empty: any
};
struct StatusExpectation {
  VehicleId vehicle;
  std::string phase;   ///< a MergePhase name
  std::string reason;  ///< a StatusReason name; empty: any
};
struct Expectations {
  std::vector<VehicleId> completes, stays, returns, innocent, never_started, lost;
  std::vector<BlameExpectation> blamed;
  std::vector<StatusExpectation> statuses;
  std::optional<std::uint32_t> collisions;
  bool any() const noexcept {
    return !completes.empty() || !stays.empty() || !returns.empty() || !innocent.empty() || !never_started.empty() ||
           !lost.empty() || !blamed.empty() || !statuses.empty() || collisions.has_value();
  }
};

struct Plan {
  std::string name;
  std::uint64_t seed = 1;
  std::string vendor = "cyclonedds";
  ClockMode clock = ClockMode::lockstep;
  Duration step = std::chrono::milliseconds{100};
  Duration until = std::chrono::seconds{60};
  int domain_id = 0;
  Params params;
  std::vector<PlannedVehicle> vehicles;  ///< placed vehicles first, then generated traffic
  ChannelFaults channel_faults;          ///< at every receiver's seam
  Expectations expect;
};

/// A problem found in a scenario file, with its place.
struct Problem {
  std::string file;
  int line = 0;    ///< 1-based; 0 when the problem is not tied to a line
  int column = 0;  ///< 1-based; 0 when unknown
  std::string message;
};
/// @return "file:line:column: message" (the form compilers use, so editors can jump there).
std::string to_string(const Problem& p);

using PlanOrProblems = std::variant<Plan, std::vector<Problem>>;

/// Overrides from the command line (row fleet --vendor --seed --vehicles --flow --until).
struct Overrides {
  std::optional<std::string> vendor;
  std::optional<std::uint64_t> seed;
  std::optional<std::size_t> vehicles;  ///< cap on the number of vehicles (generated traffic is cut first)
  std::optional<double> flow_veh_h;     ///< replaces the flow of every traffic block
  std::optional<double> until_s;
};

/// @brief Parses scenario text and checks it: syntax (with line and column), schema version, ids, lanes, speeds,
/// parameters (validate(Params)), vendors; then expands traffic with the seed.
/// @param file the name to report problems under.
PlanOrProblems parse(const std::string& text, const std::string& file, const Overrides& overrides = {});

/// Reads `path` and parses it. A missing or unreadable file is one Problem.
PlanOrProblems load(const std::string& path, const Overrides& overrides = {});

/// The built-in default scenario: the paper's Fig 2 situation, one merging vehicle among log-normal traffic at
/// 1200 veh/h (about 20 vehicles), new strategy, Cyclone DDS, lockstep.
const std::string& default_scenario_text();

/// @return a 64-bit seed for vehicle number `index` of a run seeded `seed` (SplitMix64 of both).
std::uint64_t vehicle_seed(std::uint64_t seed, std::size_t index) noexcept;

/// @return the seed of the faulty channel at the seam of a vehicle whose own stream is seeded `vehicle_seed`.
std::uint64_t channel_seed(std::uint64_t vehicle_seed) noexcept;

}  // namespace row::scenario
