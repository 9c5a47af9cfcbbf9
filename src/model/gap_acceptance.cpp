#include "row/model/gap_acceptance.hpp"

#include <cmath>

#include "row/model/areas.hpp"

namespace row {
namespace {

// Speeds within [0, v_max], gaps and accelerations finite: otherwise nothing can be judged and the gap is refused
// (a comparison with NaN is false, so without this check a NaN gap would pass every row).
bool scene_speeds_valid(const GapScene& s, const Params& p) {
  if (!speed_in_range(s.v_ego_mps, p)) return false;
  for (const auto* n : {&s.l1, &s.l2, &s.f2}) {
    if (*n &&
        (!speed_in_range((*n)->speed_mps, p) || !std::isfinite((*n)->gap_m) || !std::isfinite((*n)->accel_mps2))) {
      return false;
    }
  }
  return true;
}

// Rows 1, 2 and 4 of Eq 2 and Eq 3, which the two rules share.
void check_leaders_and_accelerations(const GapScene& s, const Params& p, GapVerdict& v) {
  if (s.l1 && s.l1->gap_m < *forbidden_l1(s.v_ego_mps, s.l1->speed_mps, p)) v.fail(GapCondition::l1_forbidden);
  if (s.l2 && s.l2->gap_m < *forbidden_l2(s.v_ego_mps, s.l2->speed_mps, p)) v.fail(GapCondition::l2_forbidden);
  const double tol = p.accel_tolerance_mps2;
  if (s.f2 && s.f2->accel_mps2 > tol) v.fail(GapCondition::f2_accelerating);
  if (s.l1 && s.l1->accel_mps2 < -tol) v.fail(GapCondition::l1_braking);
  if (s.l2 && s.l2->accel_mps2 < -tol) v.fail(GapCondition::l2_braking);
}

}  // namespace

const char* to_string(GapCondition c) noexcept {
  switch (c) {
    case GapCondition::invalid_speed: return "invalid_speed";
    case GapCondition::l1_forbidden: return "l1_forbidden";
    case GapCondition::l2_forbidden: return "l2_forbidden";
    case GapCondition::f2_negotiable: return "f2_negotiable";
    case GapCondition::f2_forbidden: return "f2_forbidden";
    case GapCondition::f2_beyond_negotiable: return "f2_beyond_negotiable";
    case GapCondition::f2_accelerating: return "f2_accelerating";
    case GapCondition::l1_braking: return "l1_braking";
    case GapCondition::l2_braking: return "l2_braking";
    case GapCondition::rss_front_l1: return "rss_front_l1";
    case GapCondition::rss_front_l2: return "rss_front_l2";
    case GapCondition::rss_rear_f2: return "rss_rear_f2";
  }
  return "unknown";
}

std::string GapVerdict::describe() const {
  if (accepted()) return "accepted";
  std::string out;
  for (std::size_t i = 0; i < gap_condition_count; ++i) {
    const auto c = static_cast<GapCondition>(i);
    if (!failed(c)) continue;
    if (!out.empty()) out += ',';
    out += to_string(c);
  }
  return out;
}

// Eq 2
GapVerdict direct_merging_gap(const GapScene& s, const Params& p) noexcept {
  GapVerdict v;
  if (!scene_speeds_valid(s, p)) {
    v.fail(GapCondition::invalid_speed);
    return v;
  }
  check_leaders_and_accelerations(s, p, v);
  if (s.f2 && s.f2->gap_m < *negotiable_boundary_f2(s.v_ego_mps, s.f2->speed_mps, p)) {
    v.fail(GapCondition::f2_negotiable);
  }
  return v;
}

// Eq 3
GapVerdict negotiated_merging_gap(const GapScene& s, const Params& p) noexcept {
  GapVerdict v;
  if (!scene_speeds_valid(s, p)) {
    v.fail(GapCondition::invalid_speed);
    return v;
  }
  check_leaders_and_accelerations(s, p, v);
  if (!s.f2) {
    v.fail(GapCondition::f2_beyond_negotiable);  // nobody to negotiate with: the gap is a direct one
    return v;
  }
  if (s.f2->gap_m < *forbidden_f2(s.v_ego_mps, s.f2->speed_mps, p)) v.fail(GapCondition::f2_forbidden);
  if (s.f2->gap_m > *negotiable_boundary_f2(s.v_ego_mps, s.f2->speed_mps, p)) {
    v.fail(GapCondition::f2_beyond_negotiable);
  }
  return v;
}

GapVerdict rss_gap(const GapScene& s, const Params& p) noexcept {
  GapVerdict v;
  if (!scene_speeds_valid(s, p)) {
    v.fail(GapCondition::invalid_speed);
    return v;
  }
  if (s.l1 && s.l1->gap_m < *rss_front(s.v_ego_mps, s.l1->speed_mps, p)) v.fail(GapCondition::rss_front_l1);
  if (s.l2 && s.l2->gap_m < *rss_front(s.v_ego_mps, s.l2->speed_mps, p)) v.fail(GapCondition::rss_front_l2);
  if (s.f2 && s.f2->gap_m < *rss_rear(s.v_ego_mps, s.f2->speed_mps, p)) v.fail(GapCondition::rss_rear_f2);
  return v;
}

const char* to_string(GapKind k) noexcept {
  switch (k) {
    case GapKind::direct: return "direct";
    case GapKind::negotiated: return "negotiated";
    case GapKind::none: return "none";
  }
  return "unknown";
}

GapKind classify_gap(const GapScene& s, const Params& p) noexcept {
  if (direct_merging_gap(s, p).accepted()) return GapKind::direct;
  if (negotiated_merging_gap(s, p).accepted()) return GapKind::negotiated;
  return GapKind::none;
}

}  // namespace row
