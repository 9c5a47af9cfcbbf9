#pragma once
/// @file
/// @brief The JUnit XML report of a conformance run, the form CI systems show: one `<testsuite>` with one
/// `<testcase>` per case (classname = the role, name = the case), `<failure>` for a failed case (message: the
/// verdict's line; text: expected and actual) and `<skipped>` for an inconclusive one.

#include <ostream>
#include <string>
#include <vector>

#include "row/conform/verdict.hpp"

namespace row::conform {

/// @param suite the testsuite's name, e.g. "row conform --role responder --peer f2 (cyclonedds)".
/// @param roles the role of each verdict's case, in the same order (the classname of each testcase).
void write_junit(std::ostream& out, const std::string& suite, const std::vector<Verdict>& verdicts,
                 const std::vector<std::string>& roles);

/// @return `text` with &, <, >, " and ' escaped for XML, and control characters other than tab and newline dropped.
std::string xml_escape(const std::string& text);

}  // namespace row::conform
