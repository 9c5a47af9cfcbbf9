#include "option_checks.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>

namespace row::cli {
namespace {

/// @return `x` as a person writes it: 3000, 0.5, 1e+06.
std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

/// @return "'text'" for a message, cut to a readable length (an option's value may be megabytes).
std::string shown_text(const std::string& text) {
  constexpr std::size_t limit = 40;
  return "'" + (text.size() <= limit ? text : text.substr(0, limit) + "...") + "'";
}

}  // namespace

std::optional<double> parse_finite(const std::string& text) {
  static const std::regex decimal{R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)"};
  if (text.size() > 64 || !std::regex_match(text, decimal)) return std::nullopt;
  errno = 0;
  const double x = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(x) || (errno == ERANGE && x != 0.0)) return std::nullopt;
  return x;
}

std::optional<std::uint64_t> parse_unsigned(const std::string& text) {
  if (text.empty() || text.size() > 64) return std::nullopt;
  std::uint64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (value > (UINT64_MAX - digit) / 10) return std::nullopt;  // value * 10 + digit > 2^64-1
    value = value * 10 + digit;
  }
  return value;
}

std::optional<std::int64_t> parse_signed(const std::string& text) {
  const bool negative = !text.empty() && text[0] == '-';
  const auto magnitude = parse_unsigned(negative ? text.substr(1) : text);
  if (!magnitude) return std::nullopt;
  const auto limit = static_cast<std::uint64_t>(INT64_MAX) + (negative ? 1U : 0U);
  if (*magnitude > limit) return std::nullopt;
  if (!negative) return static_cast<std::int64_t>(*magnitude);
  return *magnitude == limit ? INT64_MIN : -static_cast<std::int64_t>(*magnitude);
}

CLI::Validator finite_in(double lo, double hi) {
  const std::string range = "[" + number(lo) + ", " + number(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) {
        const auto x = parse_finite(text);
        if (!x) return shown_text(text) + " is not a finite decimal number";
        if (*x < lo || *x > hi) return shown_text(text) + " is not in " + range;
        return std::string{};
      },
      "NUMBER in " + range, "finite_in");
}

CLI::Validator duration_s(double hi) {
  const std::string range = "(0, " + number(hi) + "] s";
  return CLI::Validator(
      [hi, range](std::string& text) {
        const auto x = parse_finite(text);
        if (!x) return shown_text(text) + " is not a finite decimal number of seconds";
        if (!(*x > 0.0) || *x > hi) return shown_text(text) + " is not a duration in " + range;
        return std::string{};
      },
      "SECONDS in " + range, "duration_s");
}

CLI::Validator integer_in(std::int64_t lo, std::int64_t hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) {
        const auto x = parse_signed(text);
        if (!x) return shown_text(text) + " is not a decimal integer";
        if (*x < lo || *x > hi) return shown_text(text) + " is not in " + range;
        text = std::to_string(*x);  // no leading zeros: CLI11 reads "010" as octal
        return std::string{};
      },
      "INTEGER in " + range, "integer_in");
}

CLI::Validator unsigned_decimal() {
  return CLI::Validator(
      [](std::string& text) {
        const auto x = parse_unsigned(text);
        if (!x) return shown_text(text) + " is not an integer 0 .. 18446744073709551615 in decimal digits";
        text = std::to_string(*x);
        return std::string{};
      },
      "UINT64", "unsigned_decimal");
}

}  // namespace row::cli
