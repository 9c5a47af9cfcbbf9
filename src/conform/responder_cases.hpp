#pragma once
// The responder cases (the IUT is f2): each plays its part against the IUT and judges it.
#include "row/conform/counterpart.hpp"
#include "row/conform/verdict.hpp"

namespace row::conform {

/// Shows the ego's intent, waits for the IUT's state, and lets the IUT hear the kit's vehicles for 0.5 s.
/// @return false, with the failure in `not_ready`, when the IUT's state never came.
bool responder_ready(Counterpart& kit, Verdict& not_ready);

Verdict answers_within_window(Counterpart& kit);
Verdict duplicate_same_answer(Counterpart& kit);
Verdict ignores_other_addressee(Counterpart& kit);
Verdict refuses_bad_fields(Counterpart& kit);
Verdict refuses_other_lane(Counterpart& kit);
Verdict busy_while_granted(Counterpart& kit);
Verdict releases_on_status(Counterpart& kit);
Verdict releases_on_staleness(Counterpart& kit);
Verdict keeps_publishing_state(Counterpart& kit);
Verdict keeps_out_of_granted_area(Counterpart& kit);

}  // namespace row::conform
