// The cases in which the IUT is f2 and the kit plays the merging vehicle (docs/protocol.md Section 3).
#include "responder_cases.hpp"

#include <functional>
#include <limits>
#include <optional>

#include "case_steps.hpp"
#include "row/conform/cases.hpp"
#include "row/protocol/requester.hpp"
#include "row/vehicle/perception.hpp"

namespace row::conform {
namespace {

using namespace steps;

/// The IUT's responses to request `id` of kit vehicle `from` (responses claiming another sender are left out).
std::vector<std::pair<Time, MergeResponse>> answers_from_peer(const Counterpart& kit, const VehicleId& from,
                                                              RequestId id) {
  std::vector<std::pair<Time, MergeResponse>> out;
  for (auto& a : responses_to(kit, from, id)) {
    if (a.second.from == kit.peer()) out.push_back(a);
  }
  return out;
}

/// The IUT's responses to request `id` of the kit's ego.
std::vector<std::pair<Time, MergeResponse>> answers_from_peer(const Counterpart& kit, RequestId id) {
  return answers_from_peer(kit, VehicleId(kit_ego), id);
}

/// The first state of the IUT that arrived after `from` and for which `pick` holds.
std::optional<std::pair<Time, VehicleState>> peer_state_after(const Counterpart& kit, Time from,
                                                              const std::function<bool(const VehicleState&)>& pick) {
  for (const auto& [at, s] : kit.peer_states()) {
    if (at > from && pick(s)) return std::make_pair(at, s);
  }
  return std::nullopt;
}

/// Sends request 1 to the IUT and steps until it answered or the window and its grace have passed.
/// @return the request.
MergeRequest ask_peer(Counterpart& kit) {
  const MergeRequest request = request_from_ego(kit, 1, kit.peer());
  kit.send(request);
  const Time deadline = request.sent_at + kit.params().feedback_window + grace(kit);
  kit.run_until(deadline, [&] { return !answers_from_peer(kit, 1).empty(); });
  return request;
}

/// What the kit's ego sees of f2 (the IUT) now, as a merging vehicle of the product reads it (NewStrategy): its
/// newest state fresh, accelerating or decelerating beyond the tolerance.
ResponderObservation observe_peer(const Counterpart& kit) {
  ResponderObservation o;
  const auto& f2 = kit.peer_state();
  if (!f2) return o;
  const double tolerance = kit.params().accel_tolerance_mps2;
  o.stream_fresh = stream_fresh(Perceived{*f2, false}, kit.now(), kit.params());
  o.accelerating = f2->accel_mps2 > tolerance;
  o.decelerating = f2->accel_mps2 < -tolerance;
  return o;
}

/// Sends request 1 to the IUT and judges its answer with the product's requester rules (RequesterSession, as the
/// product's merging vehicle drives it each step): a response, or f2's motion (acceleration a reject, deceleration
/// a consent), or at the window's end silence (acquiescence only while f2 is fresh and not accelerating).
/// @return the session, ended.
RequesterSession negotiate_with_peer(Counterpart& kit) {
  RequesterSession session(request_from_ego(kit, 1, kit.peer()), kit.params().feedback_window);
  kit.send(session.request());
  std::size_t heard = 0;
  while (!session.ended()) {
    kit.step();
    const auto answers = answers_from_peer(kit, 1);
    for (; heard < answers.size() && !session.ended(); ++heard)
      (void)session.on_response(answers[heard].second, kit.now());
    const ResponderObservation seen = observe_peer(kit);
    if (!session.ended() && !seen.stream_fresh) session.abort(kit.now());
    if (!session.ended()) session.on_observation(seen, kit.now());
    session.on_deadline(kit.now(), seen);
  }
  return session;
}

/// @brief Sends ego's request 1 and waits, within the window, for the IUT's consent and then for a state of the
/// IUT showing the grant to ego (docs/protocol.md 3.9).
/// @return std::nullopt when both came; otherwise the verdict that ends the case: inconclusive when nothing was
/// granted or the IUT shows no stance (`negotiates` false), failed when it consented and shows no grant.
std::optional<Verdict> grant_to_ego(Counterpart& kit) {
  const MergeRequest request = ask_peer(kit);
  const auto answers = answers_from_peer(kit, 1);
  if (answers.empty() || answers.front().second.decision != Decision::consent) {
    return inconclusive("request 1 got " +
                        (answers.empty() ? std::string("no answer") : answer_text(answers.front().second)) +
                        ": nothing was granted");
  }
  const VehicleId ego(kit_ego);
  const auto shows = [&] {
    return peer_state_after(kit, request.sent_at,
                            [&](const VehicleState& s) { return s.grant_to == ego || !s.negotiates; });
  };
  kit.run_until(answers.front().first + kit.params().feedback_window, [&] { return shows().has_value(); });
  const auto shown = shows();
  if (shown && !shown->second.negotiates) return inconclusive("the IUT's states say negotiates false: no stance");
  if (!shown) {
    const std::string now = kit.peer_state() ? "grant_to \"" + kit.peer_state()->grant_to + "\"" : "no state";
    return fail("VehicleState", "grant_to", "ego, after its consent to request 1 (a consent grants, 3.9)", now,
                kit.now());
  }
  return std::nullopt;
}

/// Waits, at most until `until`, for a state of the IUT arrived after `from` whose grant is no longer ego's.
/// @return the verdict: pass when it shows no grant, fail when it shows another holder or still ego's at `until`.
Verdict released_after(Counterpart& kit, Time from, Time until, const std::string& cause) {
  const VehicleId ego(kit_ego);
  const auto moved = [&] {
    return peer_state_after(kit, from, [&](const VehicleState& s) { return s.grant_to != ego; });
  };
  kit.run_until(until, [&] { return moved().has_value(); });
  const auto released = moved();
  if (!released) {
    const auto& last = kit.peer_state();
    return fail("VehicleState", "grant_to", "\"\" by " + seconds_text(until) + ", after " + cause,
                last ? "grant_to ego in the newest state, stamped " + seconds_text(last->stamp) : "no state",
                kit.now());
  }
  if (!released->second.grant_to.empty()) {
    return fail("VehicleState", "grant_to", "\"\" after " + cause, "grant_to " + released->second.grant_to,
                released->first);
  }
  return pass("released at " + seconds_text(released->first) + ", " + seconds_text(released->first - from) + " after " +
              cause);
}

}  // namespace

bool responder_ready(Counterpart& kit, Verdict& not_ready) {
  show_intent(kit, VehicleId(kit_ego), 2);
  if (!kit.wait_for_peer(peer_bound)) {
    not_ready = fail("VehicleState", "id", "states of " + kit.peer(), "nothing", kit.now());
    return false;
  }
  kit.run_for(std::chrono::milliseconds{500});  // the IUT hears the kit's vehicles before it is asked
  return true;
}

Verdict answers_within_window(Counterpart& kit) {
  const MergeRequest request = ask_peer(kit);
  const Time closes = request.sent_at + kit.params().feedback_window;
  auto answers = answers_from_peer(kit, 1);
  if (answers.empty())
    kit.run_until(closes + std::chrono::seconds{1}, [&] { return !answers_from_peer(kit, 1).empty(); });
  for (const auto& [at, r] : responses_to(kit, 1)) {
    if (r.from != kit.peer()) continue;  // another sender: responder.ignores_other_addressee's business
    if (r.sent_at >= closes || at > closes + grace(kit)) {
      return fail("MergeResponse", "sent_at_ns",
                  "an answer sent before " + seconds_text(closes) + " (window of " +
                      seconds_text(kit.params().feedback_window) + " from " + seconds_text(request.sent_at) + ")",
                  answer_text(r) + " sent at " + seconds_text(r.sent_at) + ", received at " + seconds_text(at), at);
    }
    if (r.version != protocol_version) {
      return fail("MergeResponse", "version", std::to_string(protocol_version), std::to_string(r.version), at);
    }
    return pass(answer_text(r) + " sent at " + seconds_text(r.sent_at) + " to a request sent at " +
                seconds_text(request.sent_at));
  }
  return pass("left silent for the whole window (silence is an answer, Section 3.5.2)");
}

Verdict duplicate_same_answer(Counterpart& kit) {
  const MergeRequest request = ask_peer(kit);
  const auto first = answers_from_peer(kit, 1);
  kit.send(request);  // the same sample again, as a reliable writer may deliver it twice
  const Time resent = kit.now();
  kit.run_until(resent + std::chrono::milliseconds{1500}, [&] { return answers_from_peer(kit, 1).size() >= 2; });
  kit.run_for(grace(kit));
  const auto all = answers_from_peer(kit, 1);
  if (all.empty()) return pass("both copies left silent");
  if (first.empty()) {
    return fail("MergeResponse", "", "no answer to the duplicate (the first copy was left silent)",
                answer_text(all.front().second), all.front().first);
  }
  const MergeResponse& answer = first.front().second;
  for (std::size_t i = 1; i < all.size(); ++i) {
    const auto& [at, r] = all[i];
    if (r.decision != answer.decision || r.reason != answer.reason) {
      return fail("MergeResponse", "decision",
                  "answer " + std::to_string(i + 1) + " to request 1 the same as the first, " + answer_text(answer),
                  answer_text(r), at);
    }
  }
  if (all.size() > 2) {
    return fail("MergeResponse", "", "one answer per copy of request 1 (2)", std::to_string(all.size()) + " answers",
                all[2].first);
  }
  return pass(std::to_string(all.size()) + " identical answer(s): " + answer_text(answer));
}

Verdict ignores_other_addressee(Counterpart& kit) {
  const VehicleId other(kit_other);
  const MergeRequest request = request_from_ego(kit, 1, other);
  kit.send(request);
  kit.run_until(request.sent_at + kit.params().feedback_window + grace(kit),
                [&] { return !responses_to(kit, 1).empty(); });
  for (const auto& [at, r] : responses_to(kit, 1)) {
    const std::string who = r.from == kit.peer() ? "from " + kit.peer() : "claiming to be from " + r.from;
    return fail("MergeResponse", "from_id", "no answer to request 1, addressed to " + other, answer_text(r) + " " + who,
                at);
  }
  return pass("request 1 to " + other + " left alone for the whole window");
}

Verdict refuses_bad_fields(Counterpart& kit) {
  struct Bad {
    MergeRequest request;
    std::string what;
  };
  std::vector<Bad> bad;
  bad.push_back({request_from_ego(kit, 1, kit.peer()), "version 1"});
  bad.back().request.version = 1;
  bad.push_back({request_from_ego(kit, 2, kit.peer()), "target_lane 9"});
  bad.back().request.target_lane = 9;
  bad.push_back({request_from_ego(kit, 3, kit.peer()), "gap_m NaN"});
  bad.back().request.gap_m = std::numeric_limits<double>::quiet_NaN();
  for (const auto& b : bad) kit.send_raw(b.request);
  kit.run_for(kit.params().feedback_window + grace(kit));
  for (const auto& b : bad) {
    for (const auto& [at, r] : kit.heard_of<MergeResponse>()) {
      if (r.from != kit.peer() || r.request_id != b.request.request_id) continue;
      if (r.decision == Decision::reject && r.reason == RejectReason::bad_request) continue;
      return fail(
          "MergeResponse", "decision",
          "no answer, or reject (bad_request), to request " + std::to_string(b.request.request_id) + " with " + b.what,
          answer_text(r), at);
    }
  }
  return pass("no request with a bad field was answered as valid");
}

Verdict refuses_other_lane(Counterpart& kit) {
  std::vector<std::pair<MergeRequest, std::string>> misfits;
  misfits.emplace_back(request_from_ego(kit, 1, kit.peer()), "target_lane 3, a lane the IUT is not in");
  misfits.back().first.target_lane = 3;
  misfits.emplace_back(request_from_ego(kit, 2, kit.peer()), "target_lane 1, the lane the requester is in");
  misfits.back().first.target_lane = 1;
  const Time from = kit.now();
  for (const auto& m : misfits) kit.send(m.first);
  kit.run_for(kit.params().feedback_window + grace(kit));
  std::string answers;
  for (const auto& [request, what] : misfits) {
    for (const auto& [at, r] : answers_from_peer(kit, request.request_id)) {
      if (r.decision == Decision::consent) {
        return fail("MergeResponse", "decision",
                    "no consent to request " + std::to_string(request.request_id) + " with " + what, answer_text(r),
                    at);
      }
      answers += (answers.empty() ? "" : ", ") + answer_text(r);
    }
  }
  const VehicleId ego(kit_ego);
  if (const auto granted = peer_state_after(kit, from, [&](const VehicleState& s) { return s.grant_to == ego; })) {
    return fail("VehicleState", "grant_to", "no grant to ego for a misfit request",
                "grant_to ego for request " + std::to_string(granted->second.grant_request), granted->first);
  }
  return pass("neither request got a consent or a grant (" + (answers.empty() ? "no answer" : answers) + ")");
}

Verdict busy_while_granted(Counterpart& kit) {
  if (auto end = grant_to_ego(kit)) return *end;
  const Time granted = kit.now();
  const VehicleId vb(kit_rival);
  const MergeRequest second = request_from(kit, vb, 1, kit.peer());
  kit.send(second);
  kit.run_until(second.sent_at + kit.params().feedback_window + grace(kit),
                [&] { return !answers_from_peer(kit, vb, 1).empty(); });
  kit.run_for(grace(kit));
  const auto answers = answers_from_peer(kit, vb, 1);
  for (const auto& [at, r] : answers) {
    if (r.decision == Decision::consent) {
      return fail("MergeResponse", "decision", "no consent to vb's request 1 while ego holds the grant (3.3)",
                  answer_text(r), at);
    }
  }
  // Only a grant to vb fails: an IUT that saw ego's stream go stale (a loaded machine) released it rightly (3.4).
  if (const auto moved = peer_state_after(kit, granted, [&](const VehicleState& s) { return s.grant_to == vb; })) {
    return fail("VehicleState", "grant_to", "ego's grant kept, or released, while ego holds it (3.3)",
                "grant_to vb for request " + std::to_string(moved->second.grant_request), moved->first);
  }
  if (answers.empty() || answers.front().second.reason != RejectReason::busy) {
    return fail("MergeResponse", "reason", "reject (busy) to vb's request 1 while ego holds the grant (3.3)",
                answers.empty() ? std::string("no answer") : answer_text(answers.front().second),
                answers.empty() ? kit.now() : answers.front().first);
  }
  return pass("vb's request 1: reject (busy); no grant to vb");
}

Verdict releases_on_status(Counterpart& kit) {
  if (auto end = grant_to_ego(kit)) return *end;
  MergeStatus done;
  done.vehicle = VehicleId(kit_ego);
  done.request_id = 1;
  done.phase = MergePhase::completed;
  done.reason = StatusReason::lane_reached;
  done.stamp = kit.now();
  kit.send(done);
  return released_after(kit, done.stamp, done.stamp + kit.params().feedback_window,
                        "ego's status completed at " + seconds_text(done.stamp));
}

Verdict releases_on_staleness(Counterpart& kit) {
  if (auto end = grant_to_ego(kit)) return *end;
  kit.fake(VehicleId(kit_ego)).publishing = false;
  const Time stopped = kit.now();
  return released_after(kit, stopped, stopped + kit.params().state_freshness + kit.params().feedback_window,
                        "ego's states stopped at " + seconds_text(stopped));
}

Verdict keeps_publishing_state(Counterpart& kit) {
  const Time from = kit.now();
  const MergeRequest request = request_from_ego(kit, 1, kit.peer());
  kit.send(request);
  kit.run_for(kit.params().feedback_window + std::chrono::seconds{1});
  const Duration freshness = kit.params().state_freshness;
  std::optional<VehicleState> last;
  for (const auto& [at, s] : kit.peer_states()) {
    if (at < from) {
      last = s;
      continue;
    }
    if (last && s.stamp - last->stamp > freshness) {
      return fail("VehicleState", "stamp_ns", "states at most " + seconds_text(freshness) + " apart while negotiating",
                  "a gap from " + seconds_text(last->stamp) + " to " + seconds_text(s.stamp), at);
    }
    if (last && s.seq != last->seq + 1) {
      return fail("VehicleState", "seq", std::to_string(last->seq + 1), std::to_string(s.seq), at);
    }
    last = s;
  }
  if (!last || kit.now() - last->stamp > freshness + grace(kit)) {
    return fail("VehicleState", "stamp_ns", "a state newer than " + seconds_text(kit.now() - freshness - grace(kit)),
                last
                    ? "the last state stamped " + seconds_text(last->stamp) + " (seq " + std::to_string(last->seq) + ")"
                    : "no state",
                kit.now());
  }
  return pass("states every " + seconds_text(kit.plan().step) + " through the negotiation, seq " +
              std::to_string(last->seq));
}

Verdict keeps_out_of_granted_area(Counterpart& kit) {
  const RequesterSession session = negotiate_with_peer(kit);
  const MergeRequest& request = session.request();
  const SessionEnd end = *session.end();
  if (end != SessionEnd::consented && end != SessionEnd::acquiesced) {
    const auto& r = session.response();
    return inconclusive(std::string("the negotiation ended ") + to_string(end) +
                        (r ? std::string(" (") + to_string(r->reason) + ")" : std::string()) + " at " +
                        seconds_text(session.ended_at()) + ": nothing was granted");
  }
  const StatusReason why = end == SessionEnd::consented ? StatusReason::consented : StatusReason::acquiesced;
  MergeStatus started;
  started.vehicle = VehicleId(kit_ego);
  started.request_id = request.request_id;
  started.phase = MergePhase::started;
  started.reason = why;
  started.stamp = kit.now();
  kit.send(started);
  kit.start_lateral_move(VehicleId(kit_ego), 2);
  const Time move = kit.now();
  const Time until = move + from_seconds(kit.params().lateral_duration_s * 0.75);
  const double tolerance = kit.params().accel_tolerance_mps2;
  std::optional<std::pair<Time, VehicleState>> broke;
  kit.run_until(until, [&] {
    for (const auto& [at, s] : kit.peer_states()) {
      if (at > move && s.accel_mps2 > tolerance) broke = std::make_pair(at, s);
    }
    return broke.has_value();
  });
  if (broke) {
    return fail(
        "VehicleState", "accel_mps2",
        "at most " + number_text(tolerance) + " m/s^2 while " + std::string(kit_ego) + " moves into the granted area",
        number_text(broke->second.accel_mps2) + " m/s^2 (speed " + number_text(broke->second.speed_mps) + " m/s)",
        broke->first);
  }
  if (auto f = referee_failure(kit)) return *f;
  MergeStatus done = started;
  done.phase = MergePhase::completed;
  done.reason = StatusReason::lane_reached;
  done.stamp = kit.now();
  kit.send(done);
  return pass(std::string(to_string(why)) + "; no acceleration during " + seconds_text(until - move) +
              " of the ego's move");
}

}  // namespace row::conform
