// The scenes: scenario text generated from the paper's areas at the scene's speeds (scene.hpp).
#include "row/conform/scene.hpp"

#include <cmath>
#include <sstream>

#include "row/model/areas.hpp"
#include "row/model/params.hpp"

namespace row::conform {
namespace {

constexpr double speed_mps = 20.0;
constexpr double l2_clearance_m = 60.0;   // l2 ahead of the ego: far outside F(l2, ego) (Eq 5) at equal speeds
constexpr double other_behind_m = 150.0;  // f9 behind the IUT: no neighbour of the ego's gap
constexpr double rival_ahead_m = 10.0;    // vb beside the IUT: their merges contend (FCFS)
constexpr double merge_after_s = 3.0;     // the merging IUT wishes to merge once it has heard the kit's vehicles
constexpr double until_s = 20.0;          // longer than any case; the kit ends the IUT when a case is done

/// The clearance between ego and f2 in the middle of N: (F + (F+N)) / 2 at the scene's speeds.
double clearance_in_n(const Params& p) {
  const double f = forbidden_f2(speed_mps, speed_mps, p).value_or(0.0);
  const double fn = negotiable_boundary_f2(speed_mps, speed_mps, p).value_or(f);
  return std::round((f + fn) / 2.0 * 10.0) / 10.0;
}

std::string head(std::string_view name, const SceneOptions& o) {
  std::ostringstream s;
  s << "# Conformance scene \"" << name << "\" (row conform --scene; docs/conformance.md). Real time: run time 0 is\n"
    << "# the instant the kit gives the IUT (row vehicle --epoch-ns).\n"
    << "schema_version: 1\nname: \"conform-" << name << "\"\nseed: 1\nvendor: \"" << o.vendor << "\"\n"
    << "clock: REALTIME\nstep_s: 0.1\nuntil_s: " << until_s << "\n";
  if (o.domain_id != 0) s << "domain_id: " << o.domain_id << "\n";
  return s.str();
}

std::string vehicle(std::string_view id, int lane, double position, const std::string& role) {
  std::ostringstream s;
  s << "vehicles { id: \"" << id << "\" lane: " << lane << " position_m: " << position << " speed_mps: " << speed_mps
    << " " << role << " }\n";
  return s.str();
}

const std::string driving = "driving { responder: RATIONAL }";
const std::string merging_now = "merging { strategy: NEW target_lane: 2 }";

}  // namespace

std::vector<std::string> scene_names() { return {"responder", "merging", "merging-rival"}; }

std::optional<std::string> scene_text(std::string_view name, const VehicleId& peer, const SceneOptions& options) {
  const Params p;
  const double gap = clearance_in_n(p);
  std::ostringstream s;
  if (name == "responder") {
    const double ego = p.vehicle_length_m + gap;
    s << head(name, options) << "# The IUT is f2; the kit's ego asks it for its negotiable area.\n"
      << vehicle(peer, 2, 0.0, driving) << vehicle(kit_ego, 1, ego, merging_now)
      << vehicle(kit_l2, 2, ego + p.vehicle_length_m + l2_clearance_m, driving)
      << vehicle(kit_other, 2, -other_behind_m, driving) << vehicle(kit_rival, 3, ego, merging_now);
    return s.str();
  }
  if (name == "merging" || name == "merging-rival") {
    std::ostringstream iut;
    iut << "merging { strategy: NEW target_lane: 2 merge_after_s: " << merge_after_s << " }";
    s << head(name, options) << "# The IUT is the merging vehicle; the kit plays f2 and l2"
      << (name == "merging-rival" ? ", and vb, an earlier merger.\n" : ".\n") << vehicle(peer, 1, 0.0, iut.str())
      << vehicle(kit_f2, 2, -(p.vehicle_length_m + gap), driving)
      << vehicle(kit_l2, 2, p.vehicle_length_m + l2_clearance_m, driving);
    if (name == "merging-rival") s << vehicle(kit_rival, 3, rival_ahead_m, merging_now);
    return s.str();
  }
  return std::nullopt;
}

}  // namespace row::conform
