#pragma once
/// @file
/// @brief The case logic: what the kit's counterpart does and how it judges the IUT, one function per case,
/// written against the Counterpart (a Transport and an injected clock) only, so that it runs over any backend.
///
/// @code
///   // The IUT already runs the case's scene (scene.hpp) with the same epoch as `clock`.
///   row::conform::Counterpart kit(plan, peer, transport, clock);
///   row::conform::Verdict v = row::conform::run_case(info, kit);
///   std::cout << v.line() << '\n';
/// @endcode

#include "row/conform/catalogue.hpp"
#include "row/conform/counterpart.hpp"
#include "row/conform/verdict.hpp"

namespace row::conform {

/// How long the kit waits for the IUT's first state before it fails a case ("never heard"), in run time.
inline constexpr Duration peer_bound = std::chrono::seconds{8};

/// @brief Plays case `info` against the IUT through `kit` and judges it.
/// @return the verdict, its case_name set (took is left for the caller, who knows the wall clock).
/// Blocks for the case's run time (a few seconds) on the kit's clock.
Verdict run_case(const CaseInfo& info, Counterpart& kit);

}  // namespace row::conform
