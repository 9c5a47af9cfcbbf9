#pragma once
/// @file
/// @brief The merging vehicle's lane-change strategies behind one interface: the paper's new strategy (three
/// stages, Fig 4) and the RSS baseline (Fig 3b).
///
/// @verbatim
///   new:  longitudinal_adjustment --Eq 2--------------------------> action --> completed
///                |  --Eq 3--> negotiation --consent/acquiesced-----^   |
///                ^             |  reject / unsafe silence / gap lost    +--> returning (Section 6.2) --+
///                +-------------+---------------------------------------------------------------------+
///   rss:  longitudinal_adjustment --RSS rule--> action --> completed
/// @endverbatim
///
/// A strategy is stepped at a fixed period by its vehicle: it gets the time, its own state, what it perceives and
/// the responses addressed to it; it returns an acceleration, a lateral command and the messages to send. It reads no
/// clock and does no I/O, so the same object runs in tests, in the in-process world and in a vehicle process.

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "row/protocol/requester.hpp"
#include "row/vehicle/kinematics.hpp"
#include "row/vehicle/perception.hpp"

namespace row {

enum class Stage : std::uint8_t {
  longitudinal_adjustment = 0,  ///< Section 3.5.1: find and reach a gap
  negotiation,                  ///< Section 3.5.2: a request to f2 is open
  action,                       ///< Section 3.5.3: the lateral move
  returning,                    ///< Section 6.2: moving back to the origin lane
  completed,                    ///< in the target lane
  aborted,                      ///< given up (give_up())
};
const char* to_string(Stage s) noexcept;

/// What happened during one lane change, for summaries, traces and experiments.
struct MergeStats {
  std::uint32_t requests_sent = 0;
  std::uint32_t consented = 0;          ///< explicit or implicit consent
  std::uint32_t rejected = 0;           ///< explicit or implicit reject
  std::uint32_t acquiesced = 0;         ///< window passed in silence, f2 alive and not accelerating
  std::uint32_t unsafe_silence = 0;     ///< window passed in silence, f2 stale or accelerating
  std::uint32_t cancelled = 0;          ///< the gap went away during the window
  std::uint32_t responses_ignored = 0;  ///< unknown, late or wrongly addressed responses
  std::uint32_t requests_resent = 0;    ///< requests sent again because f2's state had not echoed them
  std::uint32_t echo_answers = 0;       ///< sessions ended by f2's echoed answer, its response not (yet) heard
  std::uint32_t unanswered = 0;         ///< windows that ended with a negotiating f2 never echoing the request
  std::uint32_t returns = 0;            ///< lateral moves abandoned (Section 6.2)
  std::optional<Time> started_at;       ///< first lateral move started
  std::optional<Time> completed_at;     ///< target lane reached
  std::optional<StatusReason> last_reason;
  /// Eq 10, computed when f2 accelerated during the move: t_elude and the time the return needed.
  std::optional<double> elude_time_s;
  std::optional<double> return_time_needed_s;
  std::uint32_t timed_out() const noexcept { return acquiesced + unsafe_silence; }
};

struct StrategyInput {
  Time now{};
  double dt_s = 0.1;
  const VehicleState* ego = nullptr;      ///< the ego's state at `now`
  const Perception* perceived = nullptr;  ///< the others at `now`
  std::vector<MergeResponse> responses;   ///< responses received since the previous step
  std::vector<MergeIntent> intents;       ///< other vehicles' turn signals (for FCFS)
};

struct StrategyOutput {
  double accel_mps2 = 0.0;
  LateralCommand lateral = LateralCommand::keep;
  double lateral_speedup = 1.0;  ///< > 1 for an evasive return
  std::vector<Message> send;
};

class LaneChangeStrategy {
 public:
  virtual ~LaneChangeStrategy() = default;
  /// @brief One step. See the file comment for the stages.
  virtual StrategyOutput step(const StrategyInput& in) = 0;
  virtual Stage stage() const noexcept = 0;
  virtual const MergeStats& stats() const noexcept = 0;
  /// Ends the lane change (budget spent, scenario over): aborted, with a status message on the next step.
  virtual void give_up(Time now) = 0;
  virtual const char* name() const noexcept = 0;
  bool finished() const noexcept { return stage() == Stage::completed || stage() == Stage::aborted; }
};

enum class StrategyKind : std::uint8_t { new_strategy = 0, rss = 1 };
const char* to_string(StrategyKind k) noexcept;

struct StrategySetup {
  StrategyKind kind = StrategyKind::new_strategy;
  VehicleId self;
  LaneIndex origin_lane = 1;
  LaneIndex target_lane = 2;
  Params params;
};

/// @return a new strategy of the given kind. Allocates.
std::unique_ptr<LaneChangeStrategy> make_strategy(const StrategySetup& setup);

// --- Building blocks shared by both strategies (strategy_parts.cpp) ------------------------------------------------

/// @brief Longitudinal adjustment (Section 3.5.1): the acceleration that brings the ego alongside the nearest gap of
/// the target lane that can take it, moving at the gap's speed; when no gap within the horizon fits, drop back
/// (drop_back_speed_delta_mps slower than the lane) so that new gaps come alongside. Never closes on l1 beyond its
/// forbidden area.
/// @param refused followers whose negotiable area is forbidden to the ego (they rejected it).
double adjustment_acceleration(const VehicleState& ego, LaneIndex origin, LaneIndex target, const Perception& perceived,
                               const std::set<VehicleId>& refused, bool rss, const Params& p);

/// @brief The scene as it will be once the ego has matched the target lane's speed (l2's, else f2's), the gaps
/// unchanged. The ego slowing down in front of f2 lengthens F(f2, ego) (Eq 6), so both strategies use a gap only
/// when their rule holds at the current speed and at this one.
GapScene at_lane_speed(const GapScene& scene) noexcept;

/// @return the acceleration that keeps the ego out of l1's forbidden area, or +inf when no braking is needed.
double follow_limit(const VehicleState& ego, const Perceived* leader, const Params& p) noexcept;

}  // namespace row
