#pragma once
/// @file
/// @brief The checks of every numeric option of `row`, in one place (CLI11 validators on the option's text).
///
/// CLI11 alone lets through what a user never meant: NaN passes CLI::Range (every comparison with NaN is false), an
/// empty string becomes 0, "-1" wraps to 2^64-1 in an unsigned option, an oversize integer is clamped, and "010" is
/// octal. These validators read the text themselves and refuse all of that with a one-line reason; a usage error
/// ends `row` with exit code 2 (exit_codes.hpp).
///
/// @code
///   cmd->add_option("--flow", o->flow, "target-lane flow, veh/h")->check(finite_in(50.0, 3000.0));
///   cmd->add_option("--seed", o->seed, "seed")->transform(unsigned_decimal());
///   cmd->add_option("--step-bound", o->step_s, "wall s")->check(duration_s());
/// @endcode
#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace row::cli {

/// The longest wall-clock bound an option may give (`--step-bound`, `--limit`, ...): one day, in seconds. Far below
/// what milliseconds or nanoseconds in 64 bits can hold, so converting a bound never overflows.
constexpr double max_bound_s = 86400.0;

/// @return the number `text` writes in decimal (an optional sign, digits, a fraction, an exponent; no blanks, no
///         "nan", "inf" or hexadecimal), when it is finite; otherwise nullopt.
std::optional<double> parse_finite(const std::string& text);

/// @return the unsigned integer `text` writes in decimal digits only (no sign, no blanks, no base prefix), when it
///         is at most 2^64-1; otherwise nullopt.
std::optional<std::uint64_t> parse_unsigned(const std::string& text);

/// @return the integer `text` writes in decimal (an optional '-', then digits), when it fits 64 bits; else nullopt.
std::optional<std::int64_t> parse_signed(const std::string& text);

/// @brief A finite decimal number in [lo, hi]: refuses NaN, infinities, the empty string, trailing junk and values
/// outside the interval.
CLI::Validator finite_in(double lo, double hi);

/// @brief A finite duration, wall seconds, in (0, hi]: a bound or limit that is neither zero, negative nor so large
/// that its conversion to milliseconds or nanoseconds overflows.
CLI::Validator duration_s(double hi = max_bound_s);

/// @brief A decimal integer in [lo, hi] (no base prefix, no blanks); use with `->transform()`: it rewrites the text
/// without leading zeros, so that CLI11 does not read "010" as octal.
CLI::Validator integer_in(std::int64_t lo, std::int64_t hi);

/// @brief An unsigned decimal integer 0 .. 2^64-1 (seeds, indices): no sign, no clamping; use with `->transform()`
/// (as integer_in()).
CLI::Validator unsigned_decimal();

}  // namespace row::cli
