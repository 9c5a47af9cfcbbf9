#pragma once
/// @file
/// @brief The outcome of one conformance case: passed, failed (what was expected and what came: message, field,
/// time) or inconclusive (the IUT chose a legal path on which the case cannot judge what it is about).

#include <optional>
#include <string>

#include "row/model/time.hpp"

namespace row::conform {

enum class Outcome : unsigned char {
  passed,
  failed,
  inconclusive,  ///< not a failure of the IUT, not a pass either: the exit code treats it as not passed
};
const char* to_string(Outcome o) noexcept;

struct Verdict {
  std::string case_name;
  Outcome outcome = Outcome::passed;
  std::string message;     ///< the message type concerned, e.g. "MergeResponse" (failures)
  std::string field;       ///< the field concerned, e.g. "decision" (failures; may be empty)
  std::string expected;    ///< what the protocol requires
  std::string actual;      ///< what came (or "nothing")
  std::optional<Time> at;  ///< run time of the offending sample or of the deadline that passed
  std::string note;        ///< for passes and inconclusive verdicts: what was seen (e.g. "consent at 1.1 s")
  Duration took{};         ///< wall time of the case, the IUT's start-up included

  bool passed() const noexcept { return outcome == Outcome::passed; }
  /// @return one line: "FAIL name: MergeResponse.decision at 4.2 s: expected ..., got ...", or "PASS name (note)".
  std::string line() const;
};

/// @return a failed verdict (the case name is filled in by the runner).
Verdict fail(std::string message, std::string field, std::string expected, std::string actual,
             std::optional<Time> at = std::nullopt);
/// @return a passed verdict with a note of what was seen.
Verdict pass(std::string note);
/// @return an inconclusive verdict saying why.
Verdict inconclusive(std::string why);

}  // namespace row::conform
