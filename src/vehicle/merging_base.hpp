#pragma once
// What the new strategy and the RSS strategy share: the stage machine around the lateral move, the reactions of
// Section 6.2 during it, the status messages. The two differ in how a move may start (start_or_negotiate).
#include <set>

#include "row/vehicle/fcfs.hpp"
#include "row/vehicle/strategy.hpp"

namespace row::detail {

class MergingBase : public LaneChangeStrategy {
 public:
  explicit MergingBase(StrategySetup setup) : setup_(std::move(setup)) {}

  StrategyOutput step(const StrategyInput& in) final;
  Stage stage() const noexcept final { return stage_; }
  const MergeStats& stats() const noexcept final { return stats_; }
  void give_up(Time now) final;

 protected:
  /// In longitudinal_adjustment: start the move (return true after calling start_move), open a negotiation, or
  /// keep adjusting (return false).
  virtual bool start_or_negotiate(const StrategyInput& in, const Neighbours& n, StrategyOutput& out) = 0;
  /// In negotiation: drive the open session. Only the new strategy negotiates.
  virtual void negotiate(const StrategyInput& in, const Neighbours& n, StrategyOutput& out);
  /// In negotiation: end the open session without a move (FCFS lost); back to longitudinal adjustment.
  virtual void end_negotiation(Time now);
  /// Turn signal before the move (new strategy) or only with it (RSS).
  virtual bool signals_before_move() const noexcept = 0;
  /// Whether the space ahead is sufficient to accelerate with f2 and complete (Section 6.2.1 ii).
  virtual bool space_ahead_sufficient(const VehicleState& ego, const Neighbours& n, double v_after) const = 0;

  void start_move(const StrategyInput& in, StatusReason why, RequestId request, StrategyOutput& out);
  void send_status(const StrategyInput& in, MergePhase phase, StatusReason why, StrategyOutput& out);
  void send_intent(const StrategyInput& in, bool active, StrategyOutput& out);
  double adjust(const StrategyInput& in) const;

  StrategySetup setup_;
  Stage stage_ = Stage::longitudinal_adjustment;
  MergeStats stats_;
  std::set<VehicleId> refused_;  // followers whose negotiable area has become forbidden to the ego
  RequestId current_request_ = 0;
  std::optional<Time> intent_since_;
  std::optional<Time> give_up_at_;
  IntentBoard intents_;                   // other vehicles' newest turn signals
  std::optional<VehicleId> yielding_to_;  // FCFS: the vehicle whose earlier intent we respect now
  std::optional<Time> retry_at_;          // FCFS: three or more contended; a new intent then
  bool following_f2_ = false;             // Section 6.2.1 ii: accelerating with f2 to complete

 private:
  void act(const StrategyInput& in, const Neighbours& n, StrategyOutput& out);
  /// FCFS before a move: @return true when the ego may go on to start_or_negotiate / negotiate this step.
  bool arbitrate(const StrategyInput& in, StrategyOutput& out);
  /// A vehicle moving into the target lane inside the ego's forbidden areas (Section 6.2.2, type 6), if any.
  const Perceived* intruder(const StrategyInput& in) const;
  void begin_return(const StrategyInput& in, const Neighbours& n, StatusReason why, double speedup,
                    StrategyOutput& out);
  /// The acceleration on the way back: the adjustment's, kept out of l1's forbidden area and, while the ego still
  /// occupies the target lane, out of l2's.
  double return_acceleration(const StrategyInput& in, const Neighbours& n) const;
};

}  // namespace row::detail
