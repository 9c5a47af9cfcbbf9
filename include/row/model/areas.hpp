#pragma once
/// @file
/// @brief The right-of-way areas of the paper (Eq 1, 4-7), Eq 10, and the RSS safe longitudinal distances.
///
/// The two-lane scene of Fig 2 (the road runs left to right, traffic moves right):
///
/// @verbatim
///   L2 (target)   [f2]--> |<- F(f2,ego) ->|<- N(f2,ego) ->|  ...  |<- F(l2,ego) ->[l2]-->
///                                                 [ego]-->
///   L1 (origin)   [f1]-->                              |<- F(l1,ego) ->[l1]-->
/// @endverbatim
///
/// A vehicle's leader owns a forbidden area behind it (Eq 1-1); V_f2 owns a forbidden and a negotiable area ahead of
/// it (Eq 6, Eq 7). Every length is a bumper-to-bumper clearance in metres, every speed in m/s, clipped at zero by
/// the [.]^+ of the paper.
///
/// Every function checks its speeds first: each must be finite and within [0, v_max]. A speed outside that range
/// gives std::nullopt, never a number. Params are assumed valid (validate(Params)). Pure, no allocation, thread-safe.

#include <optional>

#include "row/model/params.hpp"

namespace row {

/// @return true when v is finite and 0 <= v <= p.v_max_mps.
bool speed_in_range(double v_mps, const Params& p) noexcept;

/// Eq 1-2: a_f,brake = a_min,brake + (v_f / v_max) (a_max,brake - a_min,brake), the braking a follower at speed v_f
/// is assumed to apply: gentle when slow, harder when fast.
std::optional<double> braking_deceleration(double v_follower_mps, const Params& p) noexcept;

/// Eq 1-1: F(l,f) = [ v_f rho + v_f^2 / (2 a_f,brake) - v_l^2 / (2 a_max,brake) ]^+, the forbidden area the leader
/// owns behind it: room for the follower to stop after its reaction time if the leader brakes as hard as it can.
/// @param rho_s the follower's reaction time: rho_human from forbidden_f2 (Eq 6, f2 whatever its driver), rho from
///              every other caller.
std::optional<double> forbidden_area(double v_leader_mps, double v_follower_mps, double rho_s,
                                     const Params& p) noexcept;

/// Eq 4: F(l1, ego), the forbidden area of the original lane's leader; the ego follows with reaction time rho.
std::optional<double> forbidden_l1(double v_ego_mps, double v_l1_mps, const Params& p) noexcept;

/// Eq 5: F(l2, ego), the forbidden area of the target lane's leader; the ego follows with reaction time rho.
std::optional<double> forbidden_l2(double v_ego_mps, double v_l2_mps, const Params& p) noexcept;

/// Eq 6: F(f2, ego), f2's forbidden area ahead of it. f2 is the one who must brake, and may be human: rho_human.
std::optional<double> forbidden_f2(double v_ego_mps, double v_f2_mps, const Params& p) noexcept;

/// Eq 7: F(f2,ego) + N(f2,ego) = [ v_f2 rho_h + a_max,accel rho_h^2 / 2 + (v_f2 + a_max,accel rho_h)^2 /
/// (2 a_min,brake) - v_ego^2 / (2 a_max,brake) ]^+, the outer boundary of f2's negotiable area: even braking only
/// with a_min,brake after accelerating through its reaction time, f2 avoids the ego. The direct-merging criterion.
std::optional<double> negotiable_boundary_f2(double v_ego_mps, double v_f2_mps, const Params& p) noexcept;

/// N(f2, ego) = Eq 7 - Eq 6, the length of the negotiable area alone.
std::optional<double> negotiable_area_f2(double v_ego_mps, double v_f2_mps, const Params& p) noexcept;

/// RSS safe longitudinal distance (Shalev-Shwartz et al.): d_min = [ v_r rho + a_max,accel rho^2 / 2 +
/// (v_r + a_max,accel rho)^2 / (2 a_min,brake) - v_f^2 / (2 a_max,brake) ]^+ for a rear vehicle at v_r with
/// reaction time rho behind a front vehicle at v_f.
std::optional<double> rss_safe_distance(double v_front_mps, double v_rear_mps, double rho_s, const Params& p) noexcept;

/// RSS front distance: the ego (rear, automated: rho) behind a leader (l1 or l2).
std::optional<double> rss_front(double v_ego_mps, double v_leader_mps, const Params& p) noexcept;

/// RSS rear distance: f2 (rear) behind the ego. This project gives f2 the human reaction time rho_human, the same
/// conservative assumption Eq 6 makes; with it rss_rear equals Eq 7 exactly (negotiable_boundary_f2).
std::optional<double> rss_rear(double v_ego_mps, double v_f2_mps, const Params& p) noexcept;

/// Eq 10: t_elude = sqrt( [ (v_ego - v_f2) t_merging + F(f2,ego) ] / a_accel ) - rho, the time the ego has to return
/// to its lane when f2 starts to accelerate t_merging after the ego started merging. As printed in the paper (the
/// kinematic form would have 2 F / a under the root; the printed one is shorter, so it is the conservative one).
/// @param f2_accel_mps2 f2's acceleration, > 0.
/// @return std::nullopt for bad speeds or a non-positive acceleration; 0 when the bracket is negative (no time).
std::optional<double> elude_time(double v_ego_mps, double v_f2_mps, double t_merging_s, double f2_accel_mps2,
                                 const Params& p) noexcept;

}  // namespace row
