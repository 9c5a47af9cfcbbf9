#pragma once
/// @file
/// @brief First come, first served (Section 6.1.3): which of several merging vehicles that want one area of a lane
/// holds the right-of-way to it. Pure: the intents and states come in, a verdict goes out.
///
/// Two merging vehicles *contend* when they target the same lane, neither has started its
/// lateral move yet (a vehicle in its move occupies both lanes, A4, and is judged as a vehicle of the target lane),
/// and they are so close that, both merged, the rear one would be inside the front one's forbidden or negotiable
/// area (Eq 7: d < F + N with the rear one as follower).
///
/// Of two contenders from the same lane, the one in front holds the right-of-way (Fig 11 types 2 and 6: the
/// follower keeps out of the area behind its leader). Of two contenders from different lanes (type 7), the one whose
/// intent was shown first (MergeIntent::since) holds it. Tie rule: equal `since` (common in lockstep, where intents
/// are stamped with the step), the byte-wise smaller vehicle id.
/// When three or more vehicles contend for one area, every one of them but the first in FCFS order gives up for
/// now: it withdraws its intent and shows a new one after (1 + rank) * Params::fcfs_retry, rank being its place in
/// FCFS order. The first keeps its claim, so the contest always resolves (no livelock): each retry meets at most
/// the vehicles before it, and the first of those goes on.

#include <cstddef>
#include <map>
#include <optional>

#include "row/model/params.hpp"
#include "row/vehicle/perception.hpp"

namespace row {

/// The newest intent of every other vehicle, as heard.
using IntentBoard = std::map<VehicleId, MergeIntent>;

/// @return true when `a` was shown before `b` (FCFS order, ties by id).
bool precedes(const MergeIntent& a, const MergeIntent& b) noexcept;

/// @return true when `a` (at `sa`) holds the right-of-way over `b` (at `sb`), both contending (file comment).
bool holds_priority(const MergeIntent& a, const VehicleState& sa, const MergeIntent& b,
                    const VehicleState& sb) noexcept;

/// @return true when `a` (at state `sa`) and `b` (at `sb`) contend for one area (see the file comment).
bool contend(const MergeIntent& a, const VehicleState& sa, const MergeIntent& b, const VehicleState& sb,
             const Params& p) noexcept;

enum class FcfsOutcome : std::uint8_t {
  clear = 0,  ///< nobody contends, or the ego is first among two
  yield,      ///< one other vehicle contends and holds the right-of-way
  contended,  ///< three or more contend: give up for now
};
const char* to_string(FcfsOutcome o) noexcept;

struct FcfsVerdict {
  FcfsOutcome outcome = FcfsOutcome::clear;
  std::optional<VehicleId> winner;  ///< the vehicle the ego yields to (yield)
  std::size_t rank = 0;             ///< the ego's place in FCFS order among the contenders (contended)
  std::size_t contenders = 0;       ///< other vehicles contending with the ego
};

/// @brief Judges the ego's intent against the board. Only active intents of vehicles whose state is known count.
FcfsVerdict judge_fcfs(const MergeIntent& own, const VehicleState& ego, const IntentBoard& board,
                       const Perception& perceived, const Params& p);

}  // namespace row
