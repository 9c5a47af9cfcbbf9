#pragma once
/// @file
/// @brief The referee: watches every state and negotiation message, detects collisions (A4 occupancy) and
/// right-of-way violations, and names who broke the right-of-way first (principle 3: in a conflict the nonowner is
/// responsible; of two violators, the first).
///
/// Violations it knows (docs/fleet.md, "The referee"):
/// - entered_forbidden_area: a lateral move started with d(ego, f2) < F(f2, ego) (Eq 6) or d(ego, l2) < F(l2, ego)
///   (Eq 5) in the target lane, or the mover is inside F(f2, ego) later in its move without f2 having closed in;
/// - entered_negotiable_area: a lateral move started with F(f2,ego) <= d(ego, f2) < F+N (Eq 7) without f2's consent
///   or acquiescence (a started status naming a request to that f2 that f2 did not reject: consent may be read from
///   f2's motion, Section 3.5.2);
/// - entered_granted_area: a follower that granted its negotiable area accelerates, faster than the grantee, while
///   the grantee is within it (Section 6.2.1);
/// - closed_into_forbidden_area: a follower accelerates, faster than its leader, while inside the leader's
///   forbidden area (Eq 1-1);
/// - ignored_priority: a lateral move started while another vehicle's earlier intent contended for the same area
///   (FCFS, Section 6.1.3; row/vehicle/fcfs.hpp);
/// - entered_lost_area: a lateral move into the area of a vehicle the run lost (vehicle_lost()): the referee keeps
///   the lost vehicle's last state and moves it on at its last speed (the dead reckoning a merging vehicle applies to a
///   stale stream, row/vehicle/perception.hpp); as the nearest follower in the mover's target lane its F+N (Eq 7) is
///   closed to a move that starts (an owner that vanished grants nothing) and its F (Eq 6) to a move in progress; as
///   the nearest leader, its F(l2,ego) (Eq 5) is closed to both. Section 6.2: nobody merges into an area whose owner
///   disappeared.
///
/// One state per vehicle is judged per judge(): of two states of one id (a late sample released with a newer one)
/// the newer (by stamp) stands, so no vehicle is ever judged, or reported, against itself. States of a vehicle after
/// vehicle_lost() are ignored: a lost vehicle does not come back within a run.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "row/model/params.hpp"
#include "row/protocol/messages.hpp"
#include "row/vehicle/fcfs.hpp"
#include "row/vehicle/vehicle_map.hpp"

namespace row {

/// Two vehicles whose occupied areas overlap: sharing a lane (A4: both lanes during a lateral move) and less than
/// one vehicle length apart.
struct Collision {
  VehicleId rear;
  VehicleId front;
  Time at{};
};

/// @return every overlapping pair among `states`, each once, rear first; two states of one id are no pair.
std::vector<Collision> find_collisions(const std::vector<VehicleState>& states, Time now, const Params& p);

enum class ViolationKind : std::uint8_t {
  entered_forbidden_area = 0,
  entered_negotiable_area,
  entered_granted_area,
  closed_into_forbidden_area,
  ignored_priority,
  entered_lost_area,
};
const char* to_string(ViolationKind k) noexcept;

struct Violation {
  Time at{};
  VehicleId vehicle;  ///< who broke the rule
  VehicleId against;  ///< whose area it was
  ViolationKind kind = ViolationKind::entered_forbidden_area;
  std::string detail;
};

struct JudgedCollision {
  Collision collision;
  /// The first violation committed by either of the two vehicles (against any vehicle), if any; a violation by a
  /// third vehicle against one of them does not count.
  std::optional<Violation> first_violation;
};

class Referee {
 public:
  explicit Referee(const Params& params) : params_(params) {}

  /// Feeds a negotiation message (intents, requests, responses, status); other messages are ignored.
  void observe(const Message& m);
  /// @brief Judges the states of all vehicles at `now` (after the messages of the step were observed).
  void judge(Time now, const std::vector<VehicleState>& states);
  /// @brief The run goes on without `id` from the next judge() on: its newest judged state becomes its last one
  /// (entered_lost_area above); its later states are ignored, its intent no longer contends. Idempotent.
  /// @return false when no state of `id` was judged before (nothing to extrapolate; it is still ignored from now on).
  bool vehicle_lost(const VehicleId& id);
  /// The last states of the vehicles lost so far, as they were judged (not extrapolated), by id.
  const std::map<VehicleId, VehicleState>& lost_states() const noexcept { return lost_; }

  const std::vector<Violation>& violations() const noexcept { return violations_; }
  const std::vector<JudgedCollision>& collisions() const noexcept { return collisions_; }
  /// Every collision in the states of the last judge() (find_collisions of them), reported before or not.
  const std::vector<Collision>& collisions_now() const noexcept { return now_colliding_; }

 private:
  void judge_lane_change(Time now, const VehicleState& mover, const std::vector<VehicleState>& states);
  void judge_move_in_progress(Time now, const VehicleState& mover, const std::vector<VehicleState>& states);
  void judge_lost_areas(Time now, const VehicleState& mover, bool starts, const std::vector<VehicleState>& states,
                        const std::vector<VehicleState>& phantoms);
  std::vector<VehicleState> one_state_each(const std::vector<VehicleState>& states) const;
  /// @return true when `states` holds one state per id and no vehicle is lost: one_state_each() would copy them all.
  bool all_distinct_and_present(const std::vector<VehicleState>& states);
  void add(Violation v);

  Params params_;
  VehicleMap<VehicleState> previous_;                              // states at the previous judge()
  std::map<std::pair<VehicleId, RequestId>, VehicleId> requests_;  // (requester, id) -> addressee
  std::map<VehicleId, VehicleId> granted_;                         // responder -> grantee (explicit or silent)
  std::set<std::pair<VehicleId, RequestId>> rejected_;             // requests their addressee rejected explicitly
  std::map<VehicleId, MergeStatus> started_;                       // newest started status per vehicle
  std::map<VehicleId, MergeIntent> intents_;                       // newest intent per vehicle
  std::map<VehicleId, Time> move_started_at_;                      // when each vehicle's newest lateral move began
  std::set<std::pair<VehicleId, VehicleId>> collided_;             // pairs already reported
  std::set<std::tuple<VehicleId, VehicleId, ViolationKind>> reported_;
  std::vector<Violation> violations_;
  std::vector<JudgedCollision> collisions_;
  std::vector<Collision> now_colliding_;
  std::set<VehicleId> lost_ids_;               // vehicle_lost(), with a known last state or not
  std::map<VehicleId, VehicleState> lost_;     // last judged state of each lost vehicle
  std::vector<const VehicleId*> ids_scratch_;  // all_distinct_and_present(), kept to reuse its memory
  // The ids of the last judge() that all_distinct_and_present() passed, in their order, and the rank of each in
  // previous_: the next judge() of the same vehicles in the same order (every step of a run) needs no sort, and
  // updates previous_ by rank.
  std::vector<VehicleId> last_ids_;
  std::vector<std::size_t> last_slots_;
  bool slots_valid_ = false;
  bool same_as_last_ = false;
  // Scratch of judge() and find_collisions(), kept to reuse their memory.
  std::vector<bool> started_scratch_;
  std::vector<std::size_t> by_position_scratch_;
  std::vector<std::pair<std::size_t, std::size_t>> close_scratch_;
};

}  // namespace row
