// run_case: the case's scene set up on the kit's side, then the case's own logic (cases.hpp).
#include "row/conform/cases.hpp"

#include "case_steps.hpp"
#include "merging_cases.hpp"
#include "responder_cases.hpp"

namespace row::conform {

Verdict run_case(const CaseInfo& info, Counterpart& kit) {
  Verdict v;
  if (info.scene == "merging-rival") steps::show_intent(kit, VehicleId(kit_rival), 2);  // heard before the IUT's
  const bool ready = info.role == Role::responder ? responder_ready(kit, v) : merging_ready(kit, v);
  if (ready) {
    switch (info.id) {
      case CaseId::responder_answers_within_window: v = answers_within_window(kit); break;
      case CaseId::responder_duplicate_same_answer: v = duplicate_same_answer(kit); break;
      case CaseId::responder_ignores_other_addressee: v = ignores_other_addressee(kit); break;
      case CaseId::responder_refuses_bad_fields: v = refuses_bad_fields(kit); break;
      case CaseId::responder_refuses_other_lane: v = refuses_other_lane(kit); break;
      case CaseId::responder_busy_while_granted: v = busy_while_granted(kit); break;
      case CaseId::responder_releases_on_status: v = releases_on_status(kit); break;
      case CaseId::responder_releases_on_staleness: v = releases_on_staleness(kit); break;
      case CaseId::responder_keeps_publishing_state: v = keeps_publishing_state(kit); break;
      case CaseId::responder_keeps_out_of_granted_area: v = keeps_out_of_granted_area(kit); break;
      case CaseId::merging_waits_for_consent: v = waits_for_consent(kit); break;
      case CaseId::merging_reject_is_forbidden: v = reject_is_forbidden(kit); break;
      case CaseId::merging_aborts_on_lost_stream: v = aborts_on_lost_stream(kit); break;
      case CaseId::merging_reports_started_completed: v = reports_started_completed(kit); break;
      case CaseId::merging_returns_when_f2_accelerates: v = returns_when_f2_accelerates(kit); break;
      case CaseId::merging_yields_to_earlier_intent: v = yields_to_earlier_intent(kit); break;
    }
  }
  v.case_name = info.name;
  return v;
}

}  // namespace row::conform
