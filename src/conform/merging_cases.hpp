#pragma once
// The merging cases (the IUT is the merging vehicle; the kit plays f2, l2 and in one scene a rival merger).
#include "row/conform/counterpart.hpp"
#include "row/conform/verdict.hpp"

namespace row::conform {

/// Waits for the IUT's state. @return false, with the failure in `not_ready`, when it never came.
bool merging_ready(Counterpart& kit, Verdict& not_ready);

Verdict waits_for_consent(Counterpart& kit);
Verdict reject_is_forbidden(Counterpart& kit);
Verdict aborts_on_lost_stream(Counterpart& kit);
Verdict reports_started_completed(Counterpart& kit);
Verdict returns_when_f2_accelerates(Counterpart& kit);
Verdict yields_to_earlier_intent(Counterpart& kit);

}  // namespace row::conform
