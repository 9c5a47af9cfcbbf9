#pragma once
/// @file
/// @brief The scenes of the conformance cases: scenario files (idl/row/scenario.proto, `clock: REALTIME`) that name
/// the implementation under test (IUT) by the id it is given and place the vehicles the kit plays around it.
///
/// The same text is what the IUT is started on (`row conform --scene NAME --peer ID` prints it) and what the kit
/// reads to place its own vehicles, so both sides agree on every position. Distances come from the paper's areas
/// at the scene's speeds: the kit's f2 (or the IUT as f2) sits in the middle of the negotiable area N, between
/// F(f2, ego) (Eq 6) and F+N (Eq 7), so that a merge needs a negotiation and a rational responder may consent.
///
///   scene "responder" (the IUT is f2):          scene "merging" (the IUT is the ego):
///     L2   f9 ...... IUT ----N---- . l2           L2   f2 ----N---- . l2
///     L1                     ego                  L1               IUT
///                                                 scene "merging-rival": as "merging", plus vb in L3 beside the
///                                                 IUT, whose intent for L2 is the earlier one (FCFS)

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "row/protocol/messages.hpp"

namespace row::conform {

struct SceneOptions {
  std::string vendor = "cyclonedds";  ///< the IUT's vendor, written into the scene
  int domain_id = 0;                  ///< 0: the fleet's default
};

/// @return the scene names: "responder", "merging", "merging-rival".
std::vector<std::string> scene_names();

/// @brief The scenario text of scene `name` with the IUT as vehicle `peer`.
/// @return std::nullopt for an unknown scene name.
std::optional<std::string> scene_text(std::string_view name, const VehicleId& peer, const SceneOptions& options);

/// The ids of the vehicles the kit plays in every scene (the IUT's id must differ from them).
inline constexpr std::string_view kit_ego = "ego";
inline constexpr std::string_view kit_f2 = "f2";
inline constexpr std::string_view kit_l2 = "l2";
inline constexpr std::string_view kit_other = "f9";  ///< responder scene: the addressee of a request not for the IUT
/// merging-rival scene: the earlier merger; responder scene: a second requester, in lane 3 beside the ego
inline constexpr std::string_view kit_rival = "vb";

}  // namespace row::conform
