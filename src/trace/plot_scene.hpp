#pragma once
/// @file
/// @brief Private: what the time-space diagram shows, in numbers, before it becomes a gnuplot script.

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "row/trace/trace.hpp"

namespace row::trace::plot {

struct Point {
  double t_s = 0.0;
  double x_m = 0.0;
};

/// A stretch of one vehicle's trajectory in one lane (or in a lateral move).
struct Segment {
  LaneIndex lane = 0;
  bool lateral = false;  ///< between lanes: occupies both (A4)
  std::vector<Point> points;
};

struct Track {
  VehicleId id;
  bool merging = false;
  std::vector<Segment> segments;
};

/// One row of the area bands: at t, f2's front bumper shifted one vehicle length (base), base + F(f2,ego) and
/// base + F + N (Eq 6, Eq 7).
struct BandRow {
  double t_s = 0.0;
  double base_m = 0.0;
  double forbidden_top_m = 0.0;
  double negotiable_top_m = 0.0;
};

/// The areas of one f2 towards one merging vehicle over a stretch of time without gaps.
struct Band {
  VehicleId merging;
  VehicleId f2;
  std::vector<BandRow> rows;
};

struct Marker {
  Point at;
  std::string label;
};

/// A MergeStatus of a merging vehicle: where it was, and what it said.
struct StatusMarker {
  Point at;
  MergePhase phase = MergePhase::started;
  std::string label;
};

/// A rectangle of the diagram: time and position ranges.
struct Window {
  std::string title;
  double t_min_s = 0.0;
  double t_max_s = 1.0;
  double x_min_m = 0.0;
  double x_max_m = 1.0;
};

struct Scene {
  std::vector<Track> tracks;  ///< the vehicles within the window, merging vehicles last (drawn on top)
  std::vector<Band> bands;
  std::vector<Marker> requests;  ///< on the requester's line
  std::vector<Marker> consents;  ///< on the responder's line
  std::vector<Marker> rejects;
  std::vector<StatusMarker> statuses;
  std::vector<Marker> names;             ///< vehicle names worth writing: merging vehicles and the f2s they asked
  std::set<LaneIndex> lanes;             ///< lanes of the drawn tracks
  std::optional<LaneIndex> origin_lane;  ///< of the first merging vehicle
  std::optional<LaneIndex> target_lane;
  double data_end_s = 0.0;  ///< the newest state's time
  Window overview;          ///< every state's time; the merging vehicles' positions with a margin
  /// One lane change up close (the completed one, else the last that returned or aborted, else the last started):
  /// from a few seconds before its started status (its negotiation) to a few after the status that ended it, with
  /// the merging vehicle and the bands around it. Absent without request or status.
  std::optional<Window> close_up;
};

/// @return the scene of `trace`, or std::nullopt when it holds no vehicle state.
std::optional<Scene> build_scene(const Trace& trace);

}  // namespace row::trace::plot
