#pragma once
/// @file
/// @brief What a fault-injection agent does, as plain data (a scenario's `fault { }` block). docs/faults.md says
/// what each one emulates and what the protocol does about it.

#include <cstdint>
#include <optional>

#include "row/protocol/messages.hpp"

namespace row {

enum class FaultKind : std::uint8_t {
  none = 0,
  /// Section 6.2.1: once the vehicle ahead of it starts moving into its lane (it is that vehicle's f2), it waits
  /// `start_after`, then accelerates at `accel_mps2` up to `up_to_speed_mps`, whatever it answered.
  accelerate_after_consent,
  /// Fig 14: once the vehicle ahead of it in its own lane starts moving out, it waits `start_after` and accelerates
  /// as if that vehicle had gone (V_f1 believing V_ego has already changed lanes).
  close_in_early,
  /// Section 6.2.2: once another vehicle starts moving into `target_lane`, it waits `start_after` and moves into
  /// `target_lane` too, with no intent, no request and no gap check.
  merge_without_negotiation,
  /// Never answers a request (drops every response it would send) and does not show an answer by its motion.
  silent,
  /// Holds every response until `delay` after the end of the request's feedback window.
  late_answers,
  /// Answers every request twice: its own answer, and one step later the opposite decision.
  contradictory_answers,
  /// Answers requests addressed to other vehicles. With `forge` the response claims to come from the addressee
  /// (only DDS Security's partitions stop that); without, it comes honestly from this vehicle.
  impersonate,
  /// Besides its own samples, writes one malformed or out-of-range sample a step (past its own validation).
  malformed_samples,
  /// `start_after` after the first request addressed to it, the process dies (SIGKILL, no goodbye).
  crash,
  /// `start_after` after the first request addressed to it, it stops publishing but stays alive.
  freeze,
  /// A merging vehicle that starts its lateral move `start_after` after it sent a request, without waiting for the
  /// answer or the end of the feedback window (the conformance kit's "merges early", docs/conformance.md).
  merge_before_answer,
};
inline constexpr FaultKind last_fault_kind = FaultKind::merge_before_answer;
const char* to_string(FaultKind k) noexcept;
/// @return the kind named `name` (as to_string writes it), if any.
std::optional<FaultKind> fault_kind_from(std::string_view name) noexcept;

struct FaultSetup {
  FaultKind kind = FaultKind::none;
  Duration start_after{};                           ///< delay after the trigger (see each kind)
  double accel_mps2 = 2.0;                          ///< accelerate_after_consent, close_in_early
  double up_to_speed_mps = 30.0;                    ///< accelerate_after_consent, close_in_early
  LaneIndex target_lane = 0;                        ///< merge_without_negotiation
  Duration delay = std::chrono::milliseconds{500};  ///< late_answers: after the window's end
  bool forge = false;                               ///< impersonate
  bool any() const noexcept { return kind != FaultKind::none; }
};

}  // namespace row
