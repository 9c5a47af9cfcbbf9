#pragma once
/// @file
/// @brief What a vehicle knows of the others: their newest states, and who its neighbours l1, f1, l2, f2 are.

#include <optional>

#include "row/core/gap_acceptance.hpp"
#include "row/core/params.hpp"
#include "row/core/vehicle_map.hpp"
#include "row/protocol/messages.hpp"

namespace row {

/// Another vehicle as perceived: its newest state, and whether its state stream was reported lost.
struct Perceived {
  VehicleState state;
  bool lost = false;
};

/// Every other vehicle's newest state, ordered by id so that iteration is reproducible.
using Perception = VehicleMap<Perceived>;

/// The four neighbours of Fig 2. Pointers into the Perception they were found in; null when absent.
struct Neighbours {
  const Perceived* l1 = nullptr;  ///< nearest ahead in the origin lane
  const Perceived* f1 = nullptr;  ///< nearest behind in the origin lane
  const Perceived* l2 = nullptr;  ///< nearest ahead in the target lane
  const Perceived* f2 = nullptr;  ///< nearest behind in the target lane
};

/// @return true while `v` occupies `lane` (its own lane, or both lanes during a lateral move, A4).
bool occupies_lane(const VehicleState& v, LaneIndex lane) noexcept;

/// @brief Finds l1, f1 (in `origin`) and l2, f2 (in `target`) around `ego`. "Ahead" means a front bumper ahead of
/// the ego's front bumper. Vehicles beyond `horizon_m` are not neighbours.
Neighbours find_neighbours(const VehicleState& ego, LaneIndex origin, LaneIndex target, const Perception& perceived,
                           double horizon_m);

/// @return d(ego, leader): from the ego's front bumper to the leader's rear.
double gap_ahead(const VehicleState& ego, const VehicleState& leader, const Params& p) noexcept;
/// @return d(ego, follower): from the follower's front bumper to the ego's rear.
double gap_behind(const VehicleState& ego, const VehicleState& follower, const Params& p) noexcept;

/// @return the scene the gap rules judge (Eq 2, Eq 3, RSS).
GapScene gap_scene(const VehicleState& ego, const Neighbours& n, const Params& p);

/// @return true when `v`'s newest state is younger than state_freshness at `now` and its stream is not lost.
bool stream_fresh(const Perceived& v, Time now, const Params& p) noexcept;

/// @brief Dead reckoning: a vehicle whose stream is stale or lost has not stopped where it was last heard; it is
/// taken to go on at its last speed. @return `perceived` with every stale vehicle moved to where it would be at
/// `now` (its stamp unchanged, so it stays stale), or std::nullopt when every stream is fresh.
std::optional<Perception> dead_reckoned(const Perception& perceived, Time now, const Params& p);

}  // namespace row
