#pragma once
/// @file
/// @brief What a vehicle knows of the others: their newest states, and who its neighbours l1, f1, l2, f2 are.

#include <cstdint>
#include <optional>
#include <vector>

#include "row/model/gap_acceptance.hpp"
#include "row/model/params.hpp"
#include "row/protocol/messages.hpp"
#include "row/vehicle/vehicle_map.hpp"

namespace row {

/// Another vehicle as perceived: its newest state, and whether its state stream was reported lost.
struct Perceived {
  VehicleState state;
  bool lost = false;
};

/// @brief Every other vehicle's newest state, ordered by id so that iteration is reproducible; and, built on demand,
/// a lane index that lets find_neighbours answer by binary search instead of walking every vehicle.
///
/// The interface is VehicleMap's. The index lists each vehicle under the lanes it occupies (its lane, and its
/// target lane during a lateral move, A4), by position. It is rebuilt by the first find_neighbours after a change:
/// every non-const access (operator[], non-const find/begin/end, erase, clear) counts as a change, so a reference
/// obtained from operator[] must not be written to after a later find_neighbours (nothing in row keeps one). The
/// rebuild re-sorts the previous order, which positions rarely change: O(n) a step in the common case.
/// Not safe to read from two threads at once (the index is built inside const calls); nothing in row does.
class Perception : public VehicleMap<Perceived> {
  using Base = VehicleMap<Perceived>;

 public:
  /// One entry of the lane index: the vehicle at `item` (its rank in id order) in `lane` at `position_m`.
  struct LaneSlot {
    LaneIndex lane = 0;
    double position_m = 0.0;
    std::uint32_t item = 0;
    bool second = false;  ///< the slot of the target lane during a move, rather than of the lane
  };

  iterator begin() noexcept { return changed(), Base::begin(); }
  iterator end() noexcept { return changed(), Base::end(); }
  const_iterator begin() const noexcept { return Base::begin(); }
  const_iterator end() const noexcept { return Base::end(); }
  iterator find(const VehicleId& id) { return changed(), Base::find(id); }
  const_iterator find(const VehicleId& id) const { return Base::find(id); }
  Perceived& operator[](const VehicleId& id) { return changed(), Base::operator[](id); }
  std::size_t erase(const VehicleId& id) { return changed(), Base::erase(id); }
  void clear() noexcept {
    changed();
    Base::clear();
  }

  /// @return the lane index, sorted by (lane, position, item): a slot per vehicle, a second during a move; or null when
  /// a position is not finite (then no order by position exists and find_neighbours walks the map). Allocates when
  /// rebuilt.
  const std::vector<LaneSlot>* lane_index() const;

 private:
  void changed() noexcept { index_fresh_ = false; }

  mutable std::vector<LaneSlot> index_;
  mutable bool index_fresh_ = false;
  mutable bool index_usable_ = false;
};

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
/// the ego's front bumper. Vehicles beyond `horizon_m` are not neighbours. O(log n) by the Perception's lane index
/// (rebuilt, O(n) in the common case, after the Perception changed).
Neighbours find_neighbours(const VehicleState& ego, LaneIndex origin, LaneIndex target, const Perception& perceived,
                           double horizon_m);
/// @brief find_neighbours by walking every vehicle (O(n)): the definition the lane index must agree with, for tests
/// and benchmarks. Each slot is the nearest vehicle in its lane and direction; of equally near ones, the first by id.
Neighbours find_neighbours_by_walk(const VehicleState& ego, LaneIndex origin, LaneIndex target,
                                   const Perception& perceived, double horizon_m);

/// @return d(ego, leader): from the ego's front bumper to the leader's rear.
double gap_ahead(const VehicleState& ego, const VehicleState& leader, const Params& p) noexcept;
/// @return d(ego, follower): from the follower's front bumper to the ego's rear.
double gap_behind(const VehicleState& ego, const VehicleState& follower, const Params& p) noexcept;

/// @return the scene the gap rules judge (Eq 2, Eq 3, RSS).
GapScene gap_scene(const VehicleState& ego, const Neighbours& n, const Params& p);

/// @return true when `v`'s newest state is younger than state_freshness at `now` and its stream is not lost.
bool stream_fresh(const Perceived& v, Time now, const Params& p) noexcept;

/// @brief Dead reckoning: a vehicle has not stopped where its newest state put it. A vehicle whose stream is stale
/// or lost is taken to go on at its last speed (acceleration 0); one whose stream is fresh but whose newest state is
/// older than `now` (samples lost, or delayed) at its last speed and acceleration, until it would stop (speed kept
/// in [0, v_max]). @return `perceived` with every vehicle stamped before `now` moved to where it would be at `now`
/// (its stamp unchanged, so freshness is judged as before), or std::nullopt when every state is stamped `now`.
std::optional<Perception> dead_reckoned(const Perception& perceived, Time now, const Params& p);

}  // namespace row
