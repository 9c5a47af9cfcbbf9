#pragma once
/// @file
/// @brief The fleet's observer of a lockstep run: gathers every sample and releases each step once all of it has
/// arrived, in canonical order.

#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "row/fleet/clock_master.hpp"
#include "row/fleet/lockstep.hpp"

namespace row::fleet {

class StepObserver {
 public:
  explicit StepObserver(Duration step) : step_(step), inbox_(step) {}

  /// Files `m` under the step it was written in; a sample of a dropped vehicle from its drop step on is ignored.
  void add(const Message& m);
  /// @brief The run goes on without `sender` from step `from` on (ClockMaster::drop): every sample it wrote in
  /// step `from` or later, held now or arriving later, is no part of the run. Such samples are counted in no
  /// step's total, so kept they would complete a step early, or come out with a later step beside the same vehicle's
  /// newer samples (a lost vehicle that comes back). Idempotent; a second call keeps the earlier step.
  void drop(const VehicleId& sender, Step from);

  /// @brief Releases, in order, every step whose samples have all arrived (the master knows how many were written),
  /// calling on_step(k, messages) for each. @return the number of steps released by this call.
  std::size_t release(const ClockMaster& master, const std::function<void(Step, const std::vector<Message>&)>& on_step);

  /// The newest step released (-2 before any).
  Step released_through() const noexcept { return next_ - 1; }

 private:
  Duration step_;
  StepInbox inbox_;
  Step next_ = -1;
  std::map<VehicleId, Step> dropped_;  // sender -> the first step none of its samples belongs to

  bool dropped(const Message& m) const;
};

/// What one merging vehicle negotiated, from the messages on the wire. Whether and when it completed its lane change
/// is what its states show (RunJudge::completed_at), never what a status claims.
struct MergeTally {
  std::uint32_t requests = 0;
  std::uint32_t consents = 0;    ///< explicit consents from the vehicle each request was addressed to
  std::uint32_t rejects = 0;     ///< explicit rejects from the vehicle each request was addressed to
  std::uint32_t unanswered = 0;  ///< requests that got no explicit answer (acquiesced or timed out unsafe)
  std::uint32_t returns = 0;
  std::optional<MergeStatus> last_status;
};

/// An answer the tally did not count: from a vehicle the request was not addressed to, or to no request seen.
struct UncountedAnswer {
  MergeResponse answer;
  std::optional<VehicleId> addressee;  ///< the `to` of the request it answers; nullopt: no such request was seen
};

/// Tallies the negotiations of every merging vehicle from the steps of a run. A consent or reject counts only when it
/// comes from the vehicle the request was addressed to (the request's `to`) and answers a request that was seen,
/// once per request; every other answer is listed in uncounted().
class RunTally {
 public:
  void add_step(const std::vector<Message>& messages);
  const std::map<VehicleId, MergeTally>& tallies() const noexcept { return tallies_; }
  const std::vector<UncountedAnswer>& uncounted() const noexcept { return uncounted_; }

 private:
  struct Asked {
    VehicleId to;           ///< the addressee
    bool answered = false;  ///< an explicit answer from it was seen
  };
  std::map<VehicleId, MergeTally> tallies_;
  std::map<std::pair<VehicleId, RequestId>, Asked> asked_;  // (requester, request id) -> addressee
  std::vector<UncountedAnswer> uncounted_;
};

}  // namespace row::fleet
