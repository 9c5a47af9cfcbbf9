// The paper's strategy (Section 3.5, Fig 4): direct merge when Eq 2 holds; otherwise, when Eq 3 holds, ask V_f2 and
// wait up to the feedback window; consent or safe silence hands the negotiable area to the ego.
#include <optional>

#include "merging_base.hpp"
#include "row/model/areas.hpp"

namespace row::detail {
namespace {

class NewStrategy final : public MergingBase {
 public:
  using MergingBase::MergingBase;
  const char* name() const noexcept override { return "new"; }

 protected:
  bool signals_before_move() const noexcept override { return true; }

  bool space_ahead_sufficient(const VehicleState& ego, const Neighbours& n, double v_after) const override {
    if (!n.l2) return true;
    const auto needed = forbidden_l2(v_after, n.l2->state.speed_mps, setup_.params);
    return needed && gap_ahead(ego, n.l2->state, setup_.params) >= *needed;
  }

  bool start_or_negotiate(const StrategyInput& in, const Neighbours& n, StrategyOutput& out) override {
    const Params& p = setup_.params;
    const GapScene scene = gap_scene(*in.ego, n, p);
    const GapScene later = at_lane_speed(scene);
    if (direct_merging_gap(scene, p).accepted() && direct_merging_gap(later, p).accepted()) {
      start_move(in, StatusReason::direct_gap, 0, out);
      return true;
    }
    // A follower that refused us has no negotiable area for us any more: only Eq 2 can let us in in front of it.
    if (n.f2 && refused_.count(n.f2->state.id) == 0 && stream_fresh(*n.f2, in.now, p) &&
        negotiated_merging_gap(scene, p).accepted() && usable_at_lane_speed(later)) {
      MergeRequest r;
      r.request_id = ++next_request_;
      r.from = setup_.self;
      r.to = n.f2->state.id;
      r.target_lane = setup_.target_lane;
      r.sent_at = in.now;
      r.gap_m = scene.f2->gap_m;
      session_.emplace(r, p.feedback_window);
      ++stats_.requests_sent;
      current_request_ = r.request_id;
      out.send.emplace_back(r);
      stage_ = Stage::negotiation;
    }
    return false;
  }

  void negotiate(const StrategyInput& in, const Neighbours& n, StrategyOutput& out) override {
    const Params& p = setup_.params;
    RequesterSession& s = *session_;
    const VehicleId& f2_id = s.request().to;
    for (const auto& response : in.responses) {
      if (s.on_response(response, in.now) != ResponseHandling::accepted) ++stats_.responses_ignored;
    }
    const auto it = in.perceived->find(f2_id);
    const VehicleState* f2 = it != in.perceived->end() ? &it->second.state : nullptr;
    ResponderObservation seen;
    if (f2) {
      seen.stream_fresh = stream_fresh(it->second, in.now, p);
      seen.accelerating = f2->accel_mps2 > p.accel_tolerance_mps2;
      seen.decelerating = f2->accel_mps2 < -p.accel_tolerance_mps2;
      seen.negotiates = f2->negotiates;
      seen.granted_to_other = !f2->grant_to.empty() && f2->grant_to != setup_.self;
    }
    // f2 is no longer the follower of our gap, or the gap no longer meets Eq 3 rows 1-3: cancel.
    const bool same_f2 = n.f2 && n.f2->state.id == f2_id;
    if (!s.ended()) {
      const GapVerdict gap = same_f2 ? negotiated_merging_gap(gap_scene(*in.ego, n, p), p) : GapVerdict{};
      const bool gap_lost = !same_f2 || gap.failed(GapCondition::f2_forbidden) ||
                            gap.failed(GapCondition::l1_forbidden) || gap.failed(GapCondition::l2_forbidden);
      if (gap_lost) s.cancel(in.now);
    }
    // f2's state stream stopped (crashed, frozen, cut off): nothing it might say can be trusted to hold.
    if (!s.ended() && !seen.stream_fresh) s.abort(in.now);
    if (!s.ended() && f2) s.on_echo(*f2, in.now);  // version 2: the answer f2's state echoes (protocol.md 2.2, 5)
    if (!s.ended()) s.on_observation(seen, in.now);
    if (auto deadline = s.next_deadline(); deadline && in.now >= *deadline) s.on_deadline(in.now, seen);
    if (!s.ended()) {
      if (auto again = s.resend(in.now)) {
        ++stats_.requests_resent;
        out.send.emplace_back(*again);
      }
      return;
    }
    if (s.answered_by_echo()) ++stats_.echo_answers;

    switch (*s.end()) {
      case SessionEnd::consented:
      case SessionEnd::acquiesced: {
        const bool consent = *s.end() == SessionEnd::consented;
        ++(consent ? stats_.consented : stats_.acquiesced);
        // The area is ours, but the forbidden areas still bind: recheck Eq 3 rows 1-3 at this instant.
        const GapScene scene = gap_scene(*in.ego, n, p);
        const GapVerdict gap = same_f2 ? negotiated_merging_gap(scene, p) : GapVerdict{};
        const bool usable = same_f2 && !gap.failed(GapCondition::f2_forbidden) &&
                            !gap.failed(GapCondition::l1_forbidden) && !gap.failed(GapCondition::l2_forbidden) &&
                            usable_at_lane_speed(at_lane_speed(scene));
        if (usable) {
          start_move(in, consent ? StatusReason::consented : StatusReason::acquiesced, s.request().request_id, out);
        } else {
          decline(in, StatusReason::gap_lost, out);
        }
        break;
      }
      case SessionEnd::rejected: {
        ++stats_.rejected;
        // The negotiable area becomes forbidden until the next gap -- unless f2 only said it is busy (granted to
        // another vehicle for now): then it may be asked again. (Found by the spin model: refusing a busy f2
        // for good shuts the FCFS winner out; docs/protocol.md.)
        const bool busy = s.reject_reason() == RejectReason::busy;
        if (!busy) refused_.insert(f2_id);
        decline(in, StatusReason::rejected, out);
        break;
      }
      case SessionEnd::unsafe_silence:
        ++stats_.unsafe_silence;
        refused_.insert(f2_id);
        decline(in, seen.stream_fresh ? StatusReason::f2_accelerated : StatusReason::peer_lost, out);
        break;
      case SessionEnd::unanswered:
        // f2 may simply not have heard us (every send, or every echo, lost): it is not refused, and may be asked
        // again from the next step on.
        ++stats_.unanswered;
        decline(in, StatusReason::unanswered, out);
        break;
      case SessionEnd::cancelled:
        ++stats_.cancelled;
        decline(in, StatusReason::gap_lost, out);
        break;
      case SessionEnd::aborted:
        ++stats_.cancelled;
        refused_.insert(f2_id);  // its stream stopped: it has no negotiable area for us until it is heard again
        decline(in, StatusReason::peer_lost, out);
        break;
    }
    session_.reset();
  }

  void end_negotiation(Time now) override {
    if (session_) {
      session_->cancel(now);
      ++stats_.cancelled;
      session_.reset();
    }
    stage_ = Stage::longitudinal_adjustment;
  }

 private:
  // Eq 3's rows 1-3 (the areas; the acceleration row is judged on the current scene) once the ego has matched the
  // lane's speed: it must not end up in a forbidden area by slowing down.
  bool usable_at_lane_speed(const GapScene& later) const {
    const GapVerdict v = negotiated_merging_gap(later, setup_.params);
    return !v.failed(GapCondition::invalid_speed) && !v.failed(GapCondition::f2_forbidden) &&
           !v.failed(GapCondition::l1_forbidden) && !v.failed(GapCondition::l2_forbidden);
  }

  // The negotiation ended without a move: say why (the reason reaches the trace), and go on adjusting.
  void decline(const StrategyInput& in, StatusReason why, StrategyOutput& out) {
    stage_ = Stage::longitudinal_adjustment;
    send_status(in, MergePhase::declined, why, out);
  }

  std::optional<RequesterSession> session_;
  RequestId next_request_ = 0;
};

// The RSS baseline (Fig 3b): merge only when the RSS safe distances hold to l1, l2 and from f2; no negotiation; the
// turn signal comes on with the move.
class RssStrategy final : public MergingBase {
 public:
  using MergingBase::MergingBase;
  const char* name() const noexcept override { return "rss"; }

 protected:
  bool signals_before_move() const noexcept override { return false; }

  bool space_ahead_sufficient(const VehicleState& ego, const Neighbours& n, double v_after) const override {
    if (!n.l2) return true;
    const auto needed = rss_front(v_after, n.l2->state.speed_mps, setup_.params);
    return needed && gap_ahead(ego, n.l2->state, setup_.params) >= *needed;
  }

  bool start_or_negotiate(const StrategyInput& in, const Neighbours& n, StrategyOutput& out) override {
    const GapScene scene = gap_scene(*in.ego, n, setup_.params);
    if (!rss_gap(scene, setup_.params).accepted() || !rss_gap(at_lane_speed(scene), setup_.params).accepted()) {
      return false;
    }
    start_move(in, StatusReason::rss_gap, 0, out);
    return true;
  }
};

}  // namespace
}  // namespace row::detail

namespace row {

std::unique_ptr<LaneChangeStrategy> make_strategy(const StrategySetup& setup) {
  if (setup.kind == StrategyKind::rss) return std::make_unique<detail::RssStrategy>(setup);
  return std::make_unique<detail::NewStrategy>(setup);
}

const char* to_string(StrategyKind k) noexcept { return k == StrategyKind::rss ? "rss" : "new"; }

const char* to_string(Stage s) noexcept {
  switch (s) {
    case Stage::longitudinal_adjustment: return "longitudinal_adjustment";
    case Stage::negotiation: return "negotiation";
    case Stage::action: return "action";
    case Stage::returning: return "returning";
    case Stage::completed: return "completed";
    case Stage::aborted: return "aborted";
  }
  return "unknown";
}

}  // namespace row
