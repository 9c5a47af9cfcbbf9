#pragma once
/// @file
/// @brief Lockstep over a transport: which step a message belongs to, and an inbox that releases a step only when
/// all of it has arrived.
///
/// The protocol (docs/fleet.md): the clock master sends ClockTick{k, t_k, expected}; each vehicle, once it holds
/// every sample of step k-1 (`expected` in total, its own included), steps from t_k to t_k+1 on what it knew at k-1,
/// writes its messages (stamped t_k) and its state (stamped t_k+1), then StepReport{k+1, written} (StepReport{0}
/// is its "ready" after the join). The master sums the reports of k+1 into tick k+1's `expected`. Because every step
/// sees exactly the samples of the step before, in canonical order, a run is the same whatever the vendor, the host or
/// the delivery order.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "row/protocol/message_text.hpp"
#include "row/protocol/messages.hpp"

namespace row::fleet {

/// Step -1 holds the initial states (stamp 0), written before the first tick.
using Step = std::int64_t;

/// @return the step `m` was written in under a step length `step`: a state's stamp is the end of its step, every
/// other message's stamp the start. std::nullopt for ticks, reports and stamps that are not on the step grid.
std::optional<Step> written_in_step(const Message& m, Duration step) noexcept;

/// @return the time of the start of step k: k * step.
constexpr Time step_time(Step k, Duration step) noexcept { return step * k; }

/// Buffers messages by the step they were written in. Not thread-safe (one vehicle's loop owns it).
class StepInbox {
 public:
  explicit StepInbox(Duration step) : step_(step) {}

  /// Files `m` under its step; a second copy of a message is kept once. Messages that belong to no step are
  /// ignored (@return false).
  bool add(const Message& m);
  /// @return how many messages of step k are held.
  std::size_t count(Step k) const noexcept;
  /// @return the senders of the messages of step k that are held, each once, in id order.
  std::set<VehicleId> senders(Step k) const;
  /// Removes and returns the messages of step k, in canonical order (canonical_less), and everything older.
  std::vector<Message> take(Step k);

 private:
  Duration step_;
  struct Less {
    bool operator()(const Message& a, const Message& b) const { return canonical_less(a, b); }
  };
  std::map<Step, std::set<Message, Less>> by_step_;
};

}  // namespace row::fleet
