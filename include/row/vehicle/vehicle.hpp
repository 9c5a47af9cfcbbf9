#pragma once
/// @file
/// @brief One vehicle's logic: its role (merging, or driving with a responder policy), its kinematics and what it
/// says. The same object runs in the in-process world, in tests with a manual clock and in a `row vehicle` process;
/// only who delivers its inbox and who calls step() differ.
///
/// Step semantics (lockstep): step(now, ...) sees every other vehicle's state at `now` and the messages sent before
/// `now`; it decides, moves to now + dt, and appends what it sends (stamped `now`) to the outbox.

#include <memory>
#include <optional>
#include <vector>

#include "row/model/random.hpp"
#include "row/protocol/responder.hpp"
#include "row/vehicle/fault_agent.hpp"
#include "row/vehicle/kinematics.hpp"
#include "row/vehicle/perception.hpp"
#include "row/vehicle/strategy.hpp"

namespace row {

enum class Role : std::uint8_t { driving = 0, merging = 1 };
enum class ResponderKind : std::uint8_t { rational = 0, probabilistic = 1, human = 2 };
const char* to_string(Role r) noexcept;
const char* to_string(ResponderKind k) noexcept;

struct VehicleSetup {
  VehicleId id;
  LaneIndex lane = 0;
  double position_m = 0.0;
  double speed_mps = 20.0;
  double desired_speed_mps = 20.0;  ///< cruise speed when the road ahead is free
  Role role = Role::driving;
  // merging
  StrategyKind strategy = StrategyKind::new_strategy;
  LaneIndex target_lane = 0;
  Time merge_after{};  ///< the wish to change lanes starts here; before, the vehicle drives on in its lane
  // how it answers requests for its negotiable area (a merging vehicle answers too: Fig 11 types 4 and 5)
  ResponderKind responder = ResponderKind::rational;
  double consent_probability = 1.0;  ///< for probabilistic and human responders
  FaultSetup fault;                  ///< a fault-injection agent bending this vehicle's behaviour (docs/faults.md)
};

class Vehicle {
 public:
  /// @param rng this vehicle's own stream (responder draws); split it from the run's seed.
  /// @param fault the agent that bends this vehicle (built from `setup.fault` by row::make_fault_agent,
  ///        row/faults/fault_agents.hpp), or null; not owned: it must outlive the vehicle.
  Vehicle(const VehicleSetup& setup, const Params& params, Rng rng, FaultAgent* fault);
  ~Vehicle();
  Vehicle(Vehicle&&) noexcept;
  Vehicle& operator=(Vehicle&&) noexcept;

  /// @brief Advances one step. See the file comment. Allocates for the outbox.
  void step(Time now, Duration dt, const Perception& perceived, const std::vector<Message>& inbox,
            std::vector<Message>& outbox);

  /// The state at the end of the last step (stamp = that time), or the initial state (stamp 0).
  const VehicleState& state() const noexcept { return state_; }
  const VehicleSetup& setup() const noexcept { return setup_; }
  /// The merging strategy, or null for a driving vehicle.
  const LaneChangeStrategy* strategy() const noexcept { return strategy_.get(); }
  LaneChangeStrategy* strategy() noexcept { return strategy_.get(); }
  /// The responder endpoint (every vehicle has one).
  const ResponderEndpoint* responder() const noexcept { return responder_.get(); }
  /// Alive, or crashed / frozen by its fault agent: then step() does nothing and the runner stops publishing.
  Liveness liveness() const noexcept { return fault_ ? fault_->liveness() : Liveness::alive; }
  /// Samples the fault agent wrote this step past the writer's validation (malformed on purpose).
  const std::vector<Message>& raw_extras() const noexcept { return raw_extras_; }

 private:
  double driving_acceleration(Time now, const Perception& perceived);
  void answer_requests(Time now, const Perception& perceived, const std::vector<Message>& inbox,
                       std::vector<Message>& outbox);
  /// Writes the negotiation stance into the state this step publishes (docs/protocol.md 3.9).
  void show_stance(Time now);
  double merging_acceleration(Time now, Duration dt, const Perception& perceived, const std::vector<Message>& inbox,
                              std::vector<Message>& outbox);
  double grant_limit(const Perception& perceived, double a) const;

  VehicleSetup setup_;
  Params params_;
  Rng rng_;
  VehicleState state_;
  LateralState lateral_;
  double return_speedup_ = 1.0;
  std::unique_ptr<LaneChangeStrategy> strategy_;
  std::unique_ptr<ResponderEndpoint> responder_;
  FaultAgent* fault_;  // not owned
  std::vector<Message> raw_extras_;
  std::vector<MergeIntent> heard_intents_;  // before merge_after: kept for the strategy's first step
  // A silent answer shows in the motion for the length of the feedback window.
  std::optional<Answer> shown_answer_;
  Time shown_until_{};
};

}  // namespace row
