#pragma once
/// @file
/// @brief The kit's side of a case: the vehicles the kit plays (its fakes), stepped on an injected clock at the
/// scene's rate over a Transport, and a log of everything the implementation under test (IUT) wrote.
///
/// Each step k (run time t_k = k * step) the counterpart drains the transport, logs each arrival with t_k, feeds
/// the Referee (row/vehicle/referee.hpp) with every negotiation message, moves the fakes to t_k+1, publishes their
/// states stamped t_k+1 (the time their positions hold, as every vehicle stamps its state) and judges the newest
/// state of every vehicle at t_k+1. Messages the case sends are stamped t_k, so that they lie on the scene's step
/// grid like every vehicle's. Not thread-safe: one case owns it.
///
/// @code
///   Counterpart kit(plan, "f2", transport, clock);
///   if (!kit.wait_for_peer(std::chrono::seconds{5})) { /* the IUT never published its state */ }
///   kit.send(request);  // validated, stamped by the caller with kit.now()
///   kit.run_for(std::chrono::seconds{3});
///   for (const auto& a : kit.heard()) { /* a.at, a.message */ }
/// @endcode

#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "row/fleet/vehicle_runner.hpp"
#include "row/scenario/scenario.hpp"
#include "row/transport/transport.hpp"
#include "row/vehicle/referee.hpp"

namespace row::conform {

/// The clock a case runs on, injected: `now` is the run's time (0 at the scene's start, the epoch the IUT was
/// given), `sleep_until` blocks until a run time. Wall clock in `row conform`; a manual clock in unit tests. The
/// same struct as the real-time runner's clock.
using KitClock = fleet::RunClock;

/// A sample the IUT (or anyone but the kit) wrote, and the step at which the kit received it.
struct Arrival {
  Time at{};
  Message message;
};

/// One vehicle the kit plays: its state, its motion, whether it still publishes.
struct Fake {
  VehicleState state;
  double accel_mps2 = 0.0;    ///< applied from the next step on (clamped at speed 0)
  bool publishing = true;     ///< false: its state stream has stopped (the IUT must see it go stale)
  double lateral_rate = 0.0;  ///< lateral progress per second while moving (1 / lateral_duration)
};

class Counterpart {
 public:
  /// @param plan the scene (scene.hpp); every vehicle but `peer` becomes a fake, at its planned place and speed.
  /// @param peer the IUT's vehicle id.
  Counterpart(const scenario::Plan& plan, VehicleId peer, transport::Transport& transport, KitClock clock);

  /// @brief The join, for an IUT started without an epoch (`row conform --start join`, docs/conformance.md): writes
  /// each fake's initial state (stamp 0) every 100 ms of the clock until the IUT has reported ready
  /// (`StepReport{peer, step 0}`: it holds every fake's initial state), at most `bound`; then calls `start`, which
  /// makes the clock's current instant run time 0, and writes `ClockTick{0}`, whose arrival is the IUT's run time 0.
  /// The IUT's states heard meanwhile are kept as arrivals at run time 0.
  /// @return true when the IUT reported ready within `bound` (and the run has started).
  bool join(Duration bound, const std::function<void()>& start);
  /// @brief Steps until the IUT's first VehicleState has arrived, at most `bound` of run time.
  /// @return true when it arrived.
  bool wait_for_peer(Duration bound);
  /// Sleeps until the next step, drains, logs, moves and publishes the fakes, feeds the referee.
  void step();
  /// Steps for `d` of run time.
  void run_for(Duration d);
  /// @brief Steps until `done` holds after a step, at most until run time `until`.
  /// @return true when `done` held.
  bool run_until(Time until, const std::function<bool()>& done);

  /// The current step's run time: what the case stamps its messages with.
  Time now() const noexcept { return now_; }
  const scenario::Plan& plan() const noexcept { return plan_; }
  const Params& params() const noexcept { return plan_.params; }
  const VehicleId& peer() const noexcept { return peer_; }

  /// Publishes `m` through validation (and to the referee). @return the transport's status.
  transport::Status send(const Message& m);
  /// Writes `m` past validation (a malformed sample on purpose). @return the backend's status.
  transport::Status send_raw(const Message& m);

  /// The fake named `id`; the case moves it. Precondition: `id` is a vehicle of the plan other than the peer.
  Fake& fake(const VehicleId& id);
  /// Starts the fake's lateral move into `lane` (lateral_duration from the plan's params).
  void start_lateral_move(const VehicleId& id, LaneIndex lane);

  /// Everything received, in order of arrival.
  const std::vector<Arrival>& heard() const noexcept { return heard_; }
  /// The IUT's states, in order of arrival.
  std::vector<std::pair<Time, VehicleState>> peer_states() const;
  /// The IUT's newest state, if any arrived.
  const std::optional<VehicleState>& peer_state() const noexcept { return peer_state_; }
  /// @return the arrivals of type T (with their arrival time), oldest first.
  template <typename T>
  std::vector<std::pair<Time, T>> heard_of() const {
    std::vector<std::pair<Time, T>> out;
    for (const auto& a : heard_) {
      if (const auto* m = std::get_if<T>(&a.message)) out.emplace_back(a.at, *m);
    }
    return out;
  }
  /// @return when the IUT's state first showed a lateral move (target_lane != lane), and that state.
  std::optional<std::pair<Time, VehicleState>> peer_move_start() const;
  /// The referee's violations by the IUT, so far.
  std::vector<Violation> peer_violations() const;
  /// Incoming samples the kit's transport refused (malformed, wrong version, ...).
  std::uint64_t refused() const noexcept { return transport_.stats().refused_total(); }

 private:
  void publish_fakes();
  /// Drains the transport; logs each arrival at `now_`. @return true when the IUT's ready report was among them.
  bool drain_arrivals();

  scenario::Plan plan_;
  VehicleId peer_;
  transport::Transport& transport_;
  KitClock clock_;
  Time now_{};
  std::int64_t next_step_ = 0;
  std::map<VehicleId, Fake> fakes_;
  std::vector<Arrival> heard_;
  std::optional<VehicleState> peer_state_;
  Referee referee_;
  std::vector<transport::Incoming> scratch_;
};

/// @return "4.20 s": a run time for messages.
std::string seconds_text(Time t);

}  // namespace row::conform
