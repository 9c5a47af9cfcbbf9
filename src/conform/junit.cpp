// The JUnit XML report (junit.hpp).
#include "row/conform/junit.hpp"

#include <cstdio>

namespace row::conform {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

namespace {

std::string seconds(Duration d) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", to_seconds(d));
  return text;
}

}  // namespace

void write_junit(std::ostream& out, const std::string& suite, const std::vector<Verdict>& verdicts,
                 const std::vector<std::string>& roles) {
  std::size_t failures = 0;
  std::size_t skipped = 0;
  Duration total{};
  for (const auto& v : verdicts) {
    if (v.outcome == Outcome::failed) ++failures;
    if (v.outcome == Outcome::inconclusive) ++skipped;
    total += v.took;
  }
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites tests=\"" << verdicts.size() << "\" failures=\"" << failures << "\" time=\"" << seconds(total)
      << "\">\n"
      << "  <testsuite name=\"" << xml_escape(suite) << "\" tests=\"" << verdicts.size() << "\" failures=\"" << failures
      << "\" errors=\"0\" skipped=\"" << skipped << "\" time=\"" << seconds(total) << "\">\n";
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const Verdict& v = verdicts[i];
    const std::string role = i < roles.size() ? roles[i] : "";
    out << "    <testcase classname=\"row.conform." << xml_escape(role) << "\" name=\"" << xml_escape(v.case_name)
        << "\" time=\"" << seconds(v.took) << "\"";
    if (v.outcome == Outcome::passed) {
      out << "/>\n";
      continue;
    }
    out << ">\n";
    if (v.outcome == Outcome::failed) {
      out << "      <failure message=\"" << xml_escape(v.line()) << "\" type=\"" << xml_escape(v.message) << "\">"
          << "expected: " << xml_escape(v.expected) << "\nactual: " << xml_escape(v.actual) << "</failure>\n";
    } else {
      out << "      <skipped message=\"" << xml_escape(v.note) << "\"/>\n";
    }
    out << "    </testcase>\n";
  }
  out << "  </testsuite>\n</testsuites>\n";
}

}  // namespace row::conform
