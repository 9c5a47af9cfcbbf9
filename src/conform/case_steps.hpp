#pragma once
// The steps the cases share: sending the kit's request and intent, finding the IUT's answers, statuses and moves.
#include <string>
#include <vector>

#include "row/conform/counterpart.hpp"
#include "row/conform/scene.hpp"
#include "row/conform/verdict.hpp"

namespace row::conform::steps {

/// Grace for the transport after a deadline: samples written before it may arrive up to this much later.
Duration grace(const Counterpart& kit);

/// @return a request from kit vehicle `from` to `to` for lane 2, stamped now, with `from`'s gap to the IUT.
MergeRequest request_from(Counterpart& kit, const VehicleId& from, RequestId id, const VehicleId& to);
/// @return request_from(kit, ego, id, to).
MergeRequest request_from_ego(Counterpart& kit, RequestId id, const VehicleId& to);
/// Shows the intent of kit vehicle `id` (from its lane to `to_lane`, since now).
void show_intent(Counterpart& kit, const VehicleId& id, LaneIndex to_lane);

/// @return the responses addressed to kit vehicle `to` for its request `id` (from anyone), with their arrival.
std::vector<std::pair<Time, MergeResponse>> responses_to(const Counterpart& kit, const VehicleId& to, RequestId id);
/// @return responses_to(kit, ego, id).
std::vector<std::pair<Time, MergeResponse>> responses_to(const Counterpart& kit, RequestId id);
/// @return the IUT's requests (to anyone), with their arrival.
std::vector<std::pair<Time, MergeRequest>> peer_requests(const Counterpart& kit);
/// @return the IUT's statuses, with their arrival.
std::vector<std::pair<Time, MergeStatus>> peer_statuses(const Counterpart& kit);

/// @return `x` with two decimals, e.g. "2.00".
std::string number_text(double x);
/// @return "consent" or "reject (busy)".
std::string answer_text(const MergeResponse& r);
/// @return "declined (peer_lost) for request 3".
std::string status_text(const MergeStatus& s);

/// @return a failure for the IUT's first right-of-way violation (the referee's), if it broke one.
std::optional<Verdict> referee_failure(const Counterpart& kit);

}  // namespace row::conform::steps
