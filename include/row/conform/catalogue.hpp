#pragma once
/// @file
/// @brief The conformance kit's catalogue: every named case, the role of the implementation under test (IUT) it
/// checks, what it checks in one line, and the scene it needs (docs/conformance.md).
///
/// @code
///   for (const auto& c : row::conform::catalogue()) {
///     if (row::conform::matches("responder.*", c.name)) std::cout << c.name << ": " << c.description << '\n';
///   }
/// @endcode

#include <string>
#include <string_view>
#include <vector>

namespace row::conform {

/// The role the implementation under test plays; the kit plays the counterpart.
enum class Role : unsigned char {
  responder,  ///< the IUT is f2, asked for its negotiable area; the kit plays the merging vehicle
  merging,    ///< the IUT is the merging vehicle; the kit plays f2 (and l2, and a rival merger)
};
const char* to_string(Role r) noexcept;

/// What the kit's counterpart does in a case (the case logic in src/conform/ dispatches on it).
enum class CaseId : unsigned char {
  responder_answers_within_window,
  responder_duplicate_same_answer,
  responder_ignores_other_addressee,
  responder_refuses_bad_fields,
  responder_refuses_other_lane,
  responder_busy_while_granted,
  responder_releases_on_status,
  responder_releases_on_staleness,
  responder_keeps_publishing_state,
  responder_keeps_out_of_granted_area,
  merging_waits_for_consent,
  merging_reject_is_forbidden,
  merging_aborts_on_lost_stream,
  merging_reports_started_completed,
  merging_returns_when_f2_accelerates,
  merging_yields_to_earlier_intent,
};

struct CaseInfo {
  CaseId id;
  std::string name;  ///< e.g. "responder.answers_within_window"
  Role role;
  std::string description;  ///< one line
  std::string scene;        ///< the scene's name (scene.hpp): where the IUT and the kit's vehicles are
};

/// @return every case, in the order the kit runs them.
const std::vector<CaseInfo>& catalogue();

/// @brief Whether `name` is selected by `pattern`: a glob (`*`, `?`) when the pattern has no other regex syntax,
/// otherwise an ECMAScript regex that must match the whole name. The empty pattern selects everything.
/// @return false for a regex that does not compile (the CLI checks patterns with valid_pattern first).
bool matches(std::string_view pattern, std::string_view name);
/// @return true when `pattern` is a glob or a regex that compiles.
bool valid_pattern(std::string_view pattern);

}  // namespace row::conform
