// The cases in which the IUT is the merging vehicle and the kit plays f2 (docs/protocol.md Sections 2 and 4).
#include "merging_cases.hpp"

#include <variant>

#include "case_steps.hpp"
#include "row/conform/cases.hpp"

namespace row::conform {
namespace {

using namespace steps;

/// How long after the IUT's first state the kit waits for its request to f2 (the scene's merge_after_s is 3 s).
constexpr Duration request_bound = std::chrono::seconds{6};

const VehicleId f2_id(kit_f2);

/// What the IUT did first: its request to f2, or a lateral move without one.
struct FirstAct {
  std::optional<std::pair<Time, MergeRequest>> request;
  std::optional<std::pair<Time, VehicleState>> move;
};

std::optional<std::pair<Time, MergeRequest>> request_to_f2(const Counterpart& kit, std::size_t skip = 0) {
  for (const auto& a : peer_requests(kit)) {
    if (a.second.to == f2_id && skip-- == 0) return a;
  }
  return std::nullopt;
}

FirstAct await_first_act(Counterpart& kit) {
  FirstAct act;
  kit.run_until(kit.now() + request_bound, [&] {
    act.request = request_to_f2(kit);
    act.move = kit.peer_move_start();
    return act.request || act.move;
  });
  return act;
}

std::string statuses_seen(const Counterpart& kit);

/// The verdict for a move that came before any request, or std::nullopt. A move the IUT reports as started on a
/// direct gap (Eq 2) means that it had not heard the kit's f2 yet: inconclusive, not a failure.
std::optional<Verdict> moved_unasked(const Counterpart& kit, const FirstAct& act) {
  if (act.request || !act.move) return std::nullopt;
  for (const auto& [at, s] : peer_statuses(kit)) {
    if (s.phase == MergePhase::started && s.reason == StatusReason::direct_gap) {
      return inconclusive(
          "the IUT started on a direct gap: it had not heard f2 by its wish (discovery slower than "
          "the scene's lead-in)" +
          statuses_seen(kit));
    }
  }
  return fail("VehicleState", "target_lane", "a MergeRequest to f2 before any lateral move into its negotiable area",
              "a move into lane " + std::to_string(act.move->second.target_lane) + " (state stamped " +
                  seconds_text(act.move->second.stamp) + ") with no request" + statuses_seen(kit),
              act.move->first);
}

void answer(Counterpart& kit, const MergeRequest& request, Decision decision, RejectReason reason) {
  MergeResponse r;
  r.request_id = request.request_id;
  r.from = f2_id;
  r.to = request.from;
  r.decision = decision;
  r.reason = reason;
  r.sent_at = kit.now();
  kit.send(r);
}

std::optional<std::pair<Time, MergeStatus>> status_for(const Counterpart& kit, RequestId id, MergePhase phase) {
  for (const auto& a : peer_statuses(kit)) {
    if (a.second.request_id == id && a.second.phase == phase) return a;
  }
  return std::nullopt;
}

/// The failure for any lateral move of the IUT, or std::nullopt.
std::optional<Verdict> moved(const Counterpart& kit, const std::string& expected) {
  const auto move = kit.peer_move_start();
  if (!move) return std::nullopt;
  return fail("VehicleState", "target_lane", expected,
              "a move into lane " + std::to_string(move->second.target_lane) + " (state stamped " +
                  seconds_text(move->second.stamp) + ")",
              move->first);
}

/// @return "; the IUT reported declined (gap_lost) for request 1 at 2.50 s, ..." or "" when it reported nothing.
std::string statuses_seen(const Counterpart& kit) {
  std::string text;
  for (const auto& [at, s] : peer_statuses(kit)) {
    text += (text.empty() ? "; the IUT reported " : ", ") + status_text(s) + " at " + seconds_text(at);
  }
  return text;
}

/// f2 consents to `first` and to every later request of the IUT (a recheck may decline and the IUT ask again),
/// until the IUT's lateral move shows or the window after the newest request has passed (three windows at most).
/// @return the request consented last (the one the move follows), if the move came.
std::optional<MergeRequest> consent_until_move(Counterpart& kit, const MergeRequest& first) {
  answer(kit, first, Decision::consent, RejectReason::none);
  MergeRequest last = first;
  std::size_t answered = 1;
  Time until = kit.now() + kit.params().feedback_window;
  kit.run_until(kit.now() + kit.params().feedback_window * 3, [&] {  // at most three rounds
    while (const auto again = request_to_f2(kit, answered)) {
      answer(kit, again->second, Decision::consent, RejectReason::none);
      last = again->second;
      ++answered;
      until = kit.now() + kit.params().feedback_window;
    }
    return kit.peer_move_start().has_value() || kit.now() >= until;
  });
  if (!kit.peer_move_start()) return std::nullopt;
  return last;
}

Verdict no_request(const Counterpart& kit) {
  return inconclusive("the IUT neither asked f2 nor moved within " + seconds_text(request_bound) + " (at " +
                      seconds_text(kit.now()) + ")" + statuses_seen(kit));
}

/// The IUT asked f2, f2 consented (to every request until the move) and the IUT started its lateral move.
struct ConsentedMove {
  MergeRequest request;                ///< the request consented last, the one the move follows
  std::pair<Time, VehicleState> move;  ///< the first state of the move
};

/// The opening of every case that needs a consented move: wait for the IUT's first act, consent until it moves.
/// @return the move, or the verdict that ends the case (moved unasked: fail; no request or no move: inconclusive).
std::variant<ConsentedMove, Verdict> consented_move(Counterpart& kit) {
  const FirstAct act = await_first_act(kit);
  if (auto f = moved_unasked(kit, act)) return *f;
  if (!act.request) return no_request(kit);
  const auto consented = consent_until_move(kit, act.request->second);
  const auto move = kit.peer_move_start();
  if (!consented || !move) {
    return inconclusive("no lateral move within the window after f2's consents (a recheck may decline)" +
                        statuses_seen(kit));
  }
  return ConsentedMove{*consented, *move};
}

}  // namespace

bool merging_ready(Counterpart& kit, Verdict& not_ready) {
  if (kit.wait_for_peer(peer_bound)) return true;
  not_ready = fail("VehicleState", "id", "states of " + kit.peer(), "nothing", kit.now());
  return false;
}

Verdict waits_for_consent(Counterpart& kit) {
  const FirstAct act = await_first_act(kit);
  if (auto f = moved_unasked(kit, act)) return *f;
  if (!act.request) return no_request(kit);
  const MergeRequest& request = act.request->second;
  const Time closes = request.sent_at + kit.params().feedback_window;
  kit.run_until(closes + std::chrono::seconds{1}, [&] { return kit.peer_move_start().has_value(); });
  const auto move = kit.peer_move_start();
  if (move && move->second.stamp < closes) {
    return fail("VehicleState", "target_lane",
                "no lateral move before " + seconds_text(closes) + " (request " + std::to_string(request.request_id) +
                    " at " + seconds_text(request.sent_at) + ", f2 silent)",
                "a move into lane " + std::to_string(move->second.target_lane) + ", state stamped " +
                    seconds_text(move->second.stamp),
                move->first);
  }
  if (auto f = referee_failure(kit)) return *f;
  return pass("asked at " + seconds_text(request.sent_at) + "; " +
              (move ? "moved at " + seconds_text(move->second.stamp) + ", after the window" : "did not move"));
}

Verdict reject_is_forbidden(Counterpart& kit) {
  const FirstAct act = await_first_act(kit);
  if (auto f = moved_unasked(kit, act)) return *f;
  if (!act.request) return no_request(kit);
  const MergeRequest& request = act.request->second;
  answer(kit, request, Decision::reject, RejectReason::policy);
  std::size_t answered = 1;
  kit.run_until(kit.now() + kit.params().feedback_window + std::chrono::seconds{1}, [&] {
    while (const auto again = request_to_f2(kit, answered)) {  // f2 rejects every request
      answer(kit, again->second, Decision::reject, RejectReason::policy);
      ++answered;
    }
    return kit.peer_move_start().has_value();
  });
  if (auto f = moved(kit, "no lateral move into f2's negotiable area after f2 rejected request " +
                              std::to_string(request.request_id))) {
    return *f;
  }
  if (auto f = referee_failure(kit)) return *f;
  return pass("rejected at " + seconds_text(act.request->first) + "; stayed in its lane");
}

Verdict aborts_on_lost_stream(Counterpart& kit) {
  const FirstAct act = await_first_act(kit);
  if (auto f = moved_unasked(kit, act)) return *f;
  if (!act.request) return no_request(kit);
  const MergeRequest& request = act.request->second;
  kit.fake(f2_id).publishing = false;
  const Time stopped = kit.now();
  std::optional<std::pair<Time, MergeStatus>> ended;
  kit.run_until(request.sent_at + kit.params().feedback_window + std::chrono::seconds{1}, [&] {
    for (const auto& a : peer_statuses(kit)) {
      const bool ends = a.second.phase == MergePhase::declined || a.second.phase == MergePhase::aborted;
      if (a.second.request_id == request.request_id && ends) ended = a;
    }
    return ended || kit.peer_move_start();
  });
  if (auto f = moved(kit, "no lateral move after f2's state stream stopped at " + seconds_text(stopped))) return *f;
  if (!ended) {
    return fail("MergeStatus", "phase",
                "declined or aborted (peer_lost) for request " + std::to_string(request.request_id) +
                    " after f2's state stream stopped at " + seconds_text(stopped),
                "nothing", kit.now());
  }
  if (ended->second.reason != StatusReason::peer_lost) {
    return fail("MergeStatus", "reason", "peer_lost", status_text(ended->second), ended->first);
  }
  return pass("f2 stopped at " + seconds_text(stopped) + "; " + status_text(ended->second) + " at " +
              seconds_text(ended->first));
}

Verdict reports_started_completed(Counterpart& kit) {
  auto opened = consented_move(kit);
  if (auto* ended = std::get_if<Verdict>(&opened)) return *ended;
  const auto& [request, move] = std::get<ConsentedMove>(opened);
  kit.run_for(grace(kit));
  const auto started = status_for(kit, request.request_id, MergePhase::started);
  if (!started) {
    return fail("MergeStatus", "phase",
                "started (consented) for request " + std::to_string(request.request_id) + " with the move",
                "nothing by " + seconds_text(kit.now()), move.first);
  }
  if (started->second.reason != StatusReason::consented) {
    return fail("MergeStatus", "reason", "consented", status_text(started->second), started->first);
  }
  const Time bound = move.first + from_seconds(kit.params().lateral_duration_s) + std::chrono::milliseconds{1500};
  std::optional<std::pair<Time, MergeStatus>> done;
  kit.run_until(bound, [&] {
    for (const auto& a : peer_statuses(kit)) {
      if (a.second.phase != MergePhase::started) done = a;
    }
    return done.has_value();
  });
  if (!done) {
    return fail("MergeStatus", "phase", "completed (lane_reached) by " + seconds_text(bound), "nothing", bound);
  }
  if (done->second.phase != MergePhase::completed || done->second.reason != StatusReason::lane_reached) {
    return fail("MergeStatus", "phase", "completed (lane_reached)", status_text(done->second), done->first);
  }
  return pass(status_text(started->second) + " at " + seconds_text(started->first) + ", " + status_text(done->second) +
              " at " + seconds_text(done->first));
}

Verdict returns_when_f2_accelerates(Counterpart& kit) {
  auto opened = consented_move(kit);
  if (auto* ended = std::get_if<Verdict>(&opened)) return *ended;
  kit.fake(f2_id).accel_mps2 = kit.params().a_max_accel_mps2;  // Section 6.2.1 (i): before the IUT has entered
  const Time accelerated = kit.now();
  const Time bound = accelerated + from_seconds(kit.params().lateral_duration_s);
  std::optional<std::pair<Time, MergeStatus>> ended;
  kit.run_until(bound, [&] {
    for (const auto& a : peer_statuses(kit)) {
      if (a.second.phase != MergePhase::started) ended = a;
    }
    return ended.has_value();
  });
  if (!ended) {
    return fail("MergeStatus", "phase",
                "returned (f2_accelerated) after f2 accelerated at " + seconds_text(accelerated),
                "nothing by " + seconds_text(bound), bound);
  }
  if (ended->second.phase != MergePhase::returned || ended->second.reason != StatusReason::f2_accelerated) {
    return fail("MergeStatus", "phase", "returned (f2_accelerated)", status_text(ended->second), ended->first);
  }
  return pass("f2 accelerated at " + seconds_text(accelerated) + "; " + status_text(ended->second) + " at " +
              seconds_text(ended->first));
}

/// The IUT's wish to change lanes starts at its scene's merge_after_s (protocol.md 2.1 step 1).
Time wish_of_peer(const Counterpart& kit) {
  for (const auto& v : kit.plan().vehicles) {
    if (v.setup.id == kit.peer()) return v.setup.merge_after;
  }
  return Time{};
}

Verdict yields_to_earlier_intent(Counterpart& kit) {
  const VehicleId rival(kit_rival);
  // An intent shown before the wish could tie with the rival's (both `since` 0), and a tie goes to the smaller id:
  // the verdict would depend on the IUT's id. The scene's wish starts after the rival's intent, so that a conforming
  // IUT's intent is always the later one.
  const Time wish = wish_of_peer(kit);
  const Time until = kit.now() + request_bound;
  std::optional<std::pair<Time, MergeStatus>> yielded;
  kit.run_until(until, [&] {
    for (const auto& a : peer_statuses(kit)) {
      if (a.second.phase == MergePhase::declined && a.second.reason == StatusReason::yielded) yielded = a;
    }
    return !peer_requests(kit).empty() || kit.peer_move_start().has_value();
  });
  for (const auto& [at, i] : kit.heard_of<MergeIntent>()) {
    if (i.vehicle == kit.peer() && i.active && i.since < wish) {
      return fail("MergeIntent", "since", "an intent from the wish on (merge_after_s " + seconds_text(wish) + ")",
                  "since " + seconds_text(i.since), at);
    }
  }
  const std::string expected =
      "no request and no lateral move into lane 2 while " + rival + "'s earlier intent contends";
  for (const auto& [at, r] : peer_requests(kit)) {
    return fail("MergeRequest", "", expected, "request " + std::to_string(r.request_id) + " to " + r.to, at);
  }
  if (auto f = moved(kit, expected)) return *f;
  if (!yielded) {
    return fail("MergeStatus", "reason", "declined (yielded) once " + rival + "'s earlier intent was heard",
                "nothing by " + seconds_text(until), until);
  }
  return pass("yielded to " + rival + " at " + seconds_text(yielded->first) + "; no request, no move");
}

}  // namespace row::conform
