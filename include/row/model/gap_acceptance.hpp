#pragma once
/// @file
/// @brief Gap acceptance: direct merging (Eq 2), negotiated merging (Eq 3) and the RSS rule.
///
/// Each rule returns a GapVerdict that names every condition that failed, so a log or a test can say why a gap was
/// refused. An absent l1 or l2 (none within sensor range) satisfies its conditions in every rule; an absent f2
/// satisfies its conditions in Eq 2 and RSS, and fails Eq 3 (f2_beyond_negotiable: nobody to negotiate with).
///
/// @verbatim
///   L2   [f2] <-- d(ego,f2) --> . . . . . . . . <-- d(ego,l2) --> [l2]
///   L1                            [ego] <------ d(ego,l1) ------> [l1]
/// @endverbatim
/// d(ego, f2) is from f2's front bumper to the ego's rear; d(ego, l) from the ego's front to l's rear.

#include <cstdint>
#include <optional>
#include <string>

#include "row/model/params.hpp"

namespace row {

/// A neighbour as the gap rules see it.
struct GapNeighbour {
  double gap_m = 0.0;  ///< Bumper-to-bumper distance to the ego (may be negative: overlap).
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
};

struct GapScene {
  double v_ego_mps = 0.0;
  std::optional<GapNeighbour> l1, l2, f2;
};

/// The conditions of Eq 2, Eq 3 and the RSS rule, each named by what failing it means.
enum class GapCondition : std::uint8_t {
  invalid_speed = 0,     ///< A speed outside [0, v_max], or a gap/acceleration not finite: the gap is refused.
  l1_forbidden,          ///< d(ego,l1) < F(l1,ego)  (Eq 2/3, row 1)
  l2_forbidden,          ///< d(ego,l2) < F(l2,ego)  (Eq 2/3, row 2)
  f2_negotiable,         ///< d(ego,f2) < F+N: the ego would enter f2's negotiable area (Eq 2, row 3)
  f2_forbidden,          ///< d(ego,f2) < F(f2,ego): the ego would enter f2's forbidden area (Eq 3, row 3)
  f2_beyond_negotiable,  ///< d(ego,f2) > F+N: no negotiation needed, the gap is a direct one (Eq 3, row 3)
  f2_accelerating,       ///< a_f2 > 0 (Eq 2/3, row 4)
  l1_braking,            ///< a_l1 < 0 (Eq 2/3, row 4)
  l2_braking,            ///< a_l2 < 0 (Eq 2/3, row 4)
  rss_front_l1,          ///< d(ego,l1) below the RSS safe distance
  rss_front_l2,          ///< d(ego,l2) below the RSS safe distance
  rss_rear_f2,           ///< d(ego,f2) below the RSS safe distance (f2 with rho_human)
};
inline constexpr std::size_t gap_condition_count = 12;

/// @return the condition's name, e.g. "f2_forbidden".
const char* to_string(GapCondition c) noexcept;

/// Which conditions failed. Empty means the gap is accepted.
class GapVerdict {
 public:
  bool accepted() const noexcept { return failed_ == 0; }
  bool failed(GapCondition c) const noexcept { return (failed_ >> static_cast<unsigned>(c)) & 1U; }
  void fail(GapCondition c) noexcept { failed_ |= 1U << static_cast<unsigned>(c); }
  /// @return "accepted" or the failed conditions joined by ',', in enum order. Allocates.
  std::string describe() const;

 private:
  std::uint32_t failed_ = 0;
};

/// Eq 2: direct merging gap acceptance. The ego enters no forbidden area and not f2's negotiable area.
GapVerdict direct_merging_gap(const GapScene& scene, const Params& p) noexcept;

/// Eq 3: negotiated merging gap acceptance. The ego would enter f2's negotiable area but not its forbidden area.
GapVerdict negotiated_merging_gap(const GapScene& scene, const Params& p) noexcept;

/// The RSS baseline: RSS safe distances to l1 and l2 (ego with rho) and from f2 (rho_human, rss_rear).
/// RSS has no acceleration conditions and no negotiation.
GapVerdict rss_gap(const GapScene& scene, const Params& p) noexcept;

/// What the new strategy can do with a gap.
enum class GapKind : std::uint8_t { direct, negotiated, none };
const char* to_string(GapKind k) noexcept;

/// @return direct when Eq 2 holds, negotiated when Eq 3 holds, none otherwise.
GapKind classify_gap(const GapScene& scene, const Params& p) noexcept;

}  // namespace row
