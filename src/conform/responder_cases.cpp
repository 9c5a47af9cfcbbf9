// The cases in which the IUT is f2 and the kit plays the merging vehicle (docs/protocol.md Section 3).
#include "responder_cases.hpp"

#include <limits>

#include "case_steps.hpp"
#include "row/conform/cases.hpp"
#include "row/protocol/requester.hpp"
#include "row/vehicle/perception.hpp"

namespace row::conform {
namespace {

using namespace steps;

/// The IUT's responses to request `id` of the kit's ego (responses claiming another sender are left out).
std::vector<std::pair<Time, MergeResponse>> answers_from_peer(const Counterpart& kit, RequestId id) {
  std::vector<std::pair<Time, MergeResponse>> out;
  for (auto& a : responses_to(kit, id)) {
    if (a.second.from == kit.peer()) out.push_back(a);
  }
  return out;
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
