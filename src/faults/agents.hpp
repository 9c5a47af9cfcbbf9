#pragma once
// The fault-injection agents, one class a kind (fault_setup.hpp says what each does).
#include <map>
#include <utility>

#include "row/faults/fault_agents.hpp"
#include "row/model/params.hpp"

namespace row::faults {

/// Shared by the motion faults: a trigger time, then an acceleration up to a speed while the trigger lasts.
class MotionFault : public FaultAgent {
 public:
  MotionFault(const FaultSetup& s, const Params& p) : setup_(s), params_(p) {}
  double acceleration(Time now, const VehicleState& self, double chosen) override;

 protected:
  /// Starts the trigger at `now` while `on` holds, ends it when `on` stops holding.
  void track(Time now, bool on);

  FaultSetup setup_;
  Params params_;
  std::optional<Time> triggered_at_;
};

/// Section 6.2.1: f2 accelerates once the vehicle it let in starts its move.
class AccelerateAfterConsent final : public MotionFault {
 public:
  using MotionFault::MotionFault;
  void hear(Time now, const VehicleState& self, const Perception& perceived, const std::vector<Message>&) override;
};

/// Fig 14: f1 closes in as if the merging vehicle ahead had already gone.
class CloseInEarly final : public MotionFault {
 public:
  using MotionFault::MotionFault;
  void hear(Time now, const VehicleState& self, const Perception& perceived, const std::vector<Message>&) override;
};

/// Section 6.2.2: V_b merges into the lane another vehicle is entering, without negotiating.
class MergeWithoutNegotiation final : public FaultAgent {
 public:
  explicit MergeWithoutNegotiation(const FaultSetup& s) : setup_(s) {}
  void hear(Time now, const VehicleState& self, const Perception& perceived, const std::vector<Message>&) override;
  std::optional<LaneIndex> lane_change(Time now, const VehicleState& self) override;

 private:
  FaultSetup setup_;
  std::optional<Time> triggered_at_;
  bool done_ = false;
};

/// A merging vehicle that moves into the lane it asked for `start_after` after its request, answered or not.
class MergeBeforeAnswer final : public FaultAgent {
 public:
  explicit MergeBeforeAnswer(const FaultSetup& s) : setup_(s) {}
  void filter(Time now, const VehicleState& self, std::vector<Message>& outbox) override;
  std::optional<LaneIndex> lane_change(Time now, const VehicleState& self) override;

 private:
  FaultSetup setup_;
  std::optional<std::pair<Time, LaneIndex>> asked_;  // when the first request went out, and for which lane
  bool done_ = false;
};

class Silent final : public FaultAgent {
 public:
  bool shows_silent_answers() const noexcept override { return false; }
  void filter(Time now, const VehicleState& self, std::vector<Message>& outbox) override;
  void stance(Time now, VehicleState& state) override;  // says it negotiates, echoes nothing
};

class LateAnswers final : public FaultAgent {
 public:
  LateAnswers(const FaultSetup& s, const Params& p) : delay_(s.delay), window_(p.feedback_window) {}
  void hear(Time now, const VehicleState& self, const Perception& perceived,
            const std::vector<Message>& inbox) override;
  void filter(Time now, const VehicleState& self, std::vector<Message>& outbox) override;
  void stance(Time now, VehicleState& state) override;  // echoes nothing: its answers come only late, in words

 private:
  Duration delay_;
  Duration window_;
  std::map<std::pair<VehicleId, RequestId>, Time> sent_at_;  // requests to us: when they were sent
  std::vector<std::pair<Time, MergeResponse>> held_;         // responses and when they go out
};

class ContradictoryAnswers final : public FaultAgent {
 public:
  void filter(Time now, const VehicleState& self, std::vector<Message>& outbox) override;

 private:
  std::vector<MergeResponse> next_;  // the opposite answers, sent one step after the real ones
};

class Impersonate final : public FaultAgent {
 public:
  Impersonate(const FaultSetup& s, VehicleId self) : forge_(s.forge), self_(std::move(self)) {}
  void hear(Time now, const VehicleState& self, const Perception& perceived,
            const std::vector<Message>& inbox) override;
  void filter(Time now, const VehicleState& self, std::vector<Message>& outbox) override;

 private:
  bool forge_;
  VehicleId self_;
  std::vector<MergeRequest> overheard_;  // requests to others, not answered yet
};

class MalformedSamples final : public FaultAgent {
 public:
  explicit MalformedSamples(VehicleId self) : self_(std::move(self)) {}
  std::vector<Message> raw_extras(Time now, const VehicleState& self) override;

 private:
  VehicleId self_;
  std::uint64_t written_ = 0;
};

class CrashOrFreeze final : public FaultAgent {
 public:
  CrashOrFreeze(const FaultSetup& s, VehicleId self, Liveness end) : setup_(s), self_(std::move(self)), end_(end) {}
  void hear(Time now, const VehicleState& self, const Perception& perceived,
            const std::vector<Message>& inbox) override;
  Liveness liveness() const noexcept override { return dead_ ? end_ : Liveness::alive; }

 private:
  FaultSetup setup_;
  VehicleId self_;
  Liveness end_;
  std::optional<Time> triggered_at_;
  bool dead_ = false;
};

}  // namespace row::faults
