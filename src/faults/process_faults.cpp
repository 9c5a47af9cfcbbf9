// The faults of the vehicle as a whole: malformed samples, a crash, a freeze.
#include <limits>

#include "agents.hpp"

namespace row::faults {

std::vector<Message> MalformedSamples::raw_extras(Time now, const VehicleState& self) {
  // One bad sample a step, in turn: every check of the seam's validation gets its share.
  switch (written_++ % 5) {
    case 0: {
      VehicleState s = self;
      s.stamp = now;
      s.speed_mps = std::numeric_limits<double>::quiet_NaN();
      return {s};
    }
    case 1: {
      MergeRequest r;
      r.request_id = written_;
      r.from = self_;
      r.to = "not an id";
      r.target_lane = self.lane;
      r.sent_at = now;
      return {r};
    }
    case 2: {
      MergeResponse a;
      a.request_id = written_;
      a.from = self_;
      a.to = self_ + "x";
      a.decision = static_cast<Decision>(7);
      a.sent_at = now;
      return {a};
    }
    case 3: {
      MergeStatus st;
      st.vehicle = self_;
      st.phase = static_cast<MergePhase>(9);
      st.stamp = now;
      return {st};
    }
    default: {
      VehicleState s = self;
      s.stamp = now;
      s.lane = 99;
      return {s};
    }
  }
}

void CrashOrFreeze::hear(Time now, const VehicleState&, const Perception&, const std::vector<Message>& inbox) {
  for (const auto& m : inbox) {
    if (const auto* r = std::get_if<MergeRequest>(&m); r && r->to == self_ && !triggered_at_) triggered_at_ = now;
  }
  if (triggered_at_ && now >= *triggered_at_ + setup_.start_after) dead_ = true;
}

}  // namespace row::faults
