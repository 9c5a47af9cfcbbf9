// The catalogue of cases and the selection of cases by name (catalogue.hpp).
#include "row/conform/catalogue.hpp"

#include <regex>

namespace row::conform {

const char* to_string(Role r) noexcept { return r == Role::responder ? "responder" : "merging"; }

const std::vector<CaseInfo>& catalogue() {
  static const std::vector<CaseInfo> cases = {
      {CaseId::responder_answers_within_window, "responder.answers_within_window", Role::responder,
       "a well-formed request is answered before the feedback window closes, or left silent", "responder"},
      {CaseId::responder_duplicate_same_answer, "responder.duplicate_same_answer", Role::responder,
       "a duplicate of a request gets the same answer as the first copy (or again none)", "responder"},
      {CaseId::responder_ignores_other_addressee, "responder.ignores_other_addressee", Role::responder,
       "a request addressed to another vehicle gets no answer", "responder"},
      {CaseId::responder_refuses_bad_fields, "responder.refuses_bad_fields", Role::responder,
       "requests with a bad version, lane or gap are ignored or rejected bad_request, never answered as valid",
       "responder"},
      {CaseId::responder_refuses_other_lane, "responder.refuses_other_lane", Role::responder,
       "requests for a lane it is not in, or for the requester's own lane, get no consent (explicit or by a grant)",
       "responder"},
      {CaseId::responder_busy_while_granted, "responder.busy_while_granted", Role::responder,
       "while its area is granted to ego, a second requester gets no consent and the grant stays ego's", "responder"},
      {CaseId::responder_releases_on_status, "responder.releases_on_status", Role::responder,
       "the grant shown in its state is released after the holder's status completed", "responder"},
      {CaseId::responder_releases_on_staleness, "responder.releases_on_staleness", Role::responder,
       "the grant shown in its state is released after the holder's state stream stopped", "responder"},
      {CaseId::responder_keeps_publishing_state, "responder.keeps_publishing_state", Role::responder,
       "the state stream goes on (no gap above the freshness bound, seq +1) while it negotiates", "responder"},
      {CaseId::responder_keeps_out_of_granted_area, "responder.keeps_out_of_granted_area", Role::responder,
       "after consenting it does not accelerate while the requester moves into the granted area", "responder"},
      {CaseId::merging_waits_for_consent, "merging.waits_for_consent", Role::merging,
       "no lateral move into f2's negotiable area before a consent or the end of the window", "merging"},
      {CaseId::merging_reject_is_forbidden, "merging.reject_is_forbidden", Role::merging,
       "after f2 rejects, no lateral move into f2's area", "merging"},
      {CaseId::merging_aborts_on_lost_stream, "merging.aborts_on_lost_stream", Role::merging,
       "when f2's state stream stops during the window: no move, status declined/aborted (peer_lost)", "merging"},
      {CaseId::merging_reports_started_completed, "merging.reports_started_completed", Role::merging,
       "after a consent: status started (consented) with the request id, then completed (lane_reached)", "merging"},
      {CaseId::merging_returns_when_f2_accelerates, "merging.returns_when_f2_accelerates", Role::merging,
       "f2 accelerates before the IUT has entered: status returned (f2_accelerated)", "merging"},
      {CaseId::merging_yields_to_earlier_intent, "merging.yields_to_earlier_intent", Role::merging,
       "an earlier contending intent (FCFS): no request, no move, status declined (yielded)", "merging-rival"},
  };
  return cases;
}

namespace {

bool is_glob(std::string_view p) { return p.find_first_of("^$+()[]{}|\\") == std::string_view::npos; }

bool glob_match(std::string_view p, std::string_view s) {
  if (p.empty()) return s.empty();
  if (p.front() == '*') return glob_match(p.substr(1), s) || (!s.empty() && glob_match(p, s.substr(1)));
  if (s.empty()) return false;
  return (p.front() == '?' || p.front() == s.front()) && glob_match(p.substr(1), s.substr(1));
}

}  // namespace

bool valid_pattern(std::string_view pattern) {
  if (is_glob(pattern)) return true;
  try {
    std::regex{std::string(pattern)};
    return true;
  } catch (const std::regex_error&) {
    return false;
  }
}

bool matches(std::string_view pattern, std::string_view name) {
  if (pattern.empty()) return true;
  if (is_glob(pattern)) return glob_match(pattern, name);
  try {
    return std::regex_match(std::string(name), std::regex{std::string(pattern)});
  } catch (const std::regex_error&) {
    return false;
  }
}

}  // namespace row::conform
