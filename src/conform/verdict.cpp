// Verdicts and their one-line form (verdict.hpp).
#include "row/conform/verdict.hpp"

#include "row/conform/counterpart.hpp"

namespace row::conform {

const char* to_string(Outcome o) noexcept {
  switch (o) {
    case Outcome::passed: return "PASS";
    case Outcome::failed: return "FAIL";
    case Outcome::inconclusive: return "INCONCLUSIVE";
  }
  return "?";
}

std::string Verdict::line() const {
  std::string text = std::string(to_string(outcome)) + " " + case_name;
  if (outcome == Outcome::failed) {
    text += ": " + message;
    if (!field.empty()) text += "." + field;
    if (at) text += " at " + seconds_text(*at);
    text += ": expected " + expected + ", got " + actual;
  } else if (!note.empty()) {
    text += " (" + note + ")";
  }
  return text;
}

Verdict fail(std::string message, std::string field, std::string expected, std::string actual, std::optional<Time> at) {
  Verdict v;
  v.outcome = Outcome::failed;
  v.message = std::move(message);
  v.field = std::move(field);
  v.expected = std::move(expected);
  v.actual = std::move(actual);
  v.at = at;
  return v;
}

Verdict pass(std::string note) {
  Verdict v;
  v.note = std::move(note);
  return v;
}

Verdict inconclusive(std::string why) {
  Verdict v;
  v.outcome = Outcome::inconclusive;
  v.note = std::move(why);
  return v;
}

}  // namespace row::conform
