// build_scene: trajectories, negotiation markers and the F / N bands of a trace.
#include "plot_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "row/model/areas.hpp"
#include "row/vehicle/perception.hpp"

namespace row::trace::plot {
namespace {

/// Beyond the merging vehicles' range, how much road the diagram shows.
constexpr double window_margin_m = 150.0;
/// The close-up starts this long before its lane change started (to show the negotiation) and ends this long after
/// the status that ended it.
constexpr double close_up_before_s = 4.0;
constexpr double close_up_after_s = 2.0;

using StatesById = std::map<VehicleId, std::map<Time, VehicleState>>;
using StatesByStamp = std::map<Time, std::vector<const VehicleState*>>;

/// @return the state of `id` at `t`: the newest not after t, else the first one; null when `id` has no state.
const VehicleState* state_at(const StatesById& states, const VehicleId& id, Time t) {
  const auto it = states.find(id);
  if (it == states.end() || it->second.empty()) return nullptr;
  auto s = it->second.upper_bound(t);
  if (s != it->second.begin()) --s;
  return &s->second;
}

Point point_of(const VehicleState& v) { return Point{to_seconds(v.stamp), v.position_m}; }

/// One track per vehicle, cut into segments where the lane or the lateral state changes. The boundary point belongs
/// to both segments so that the line stays continuous.
Track track_of(const VehicleId& id, const std::map<Time, VehicleState>& states, bool merging) {
  Track t{id, merging, {}};
  for (const auto& [stamp, v] : states) {
    const bool lateral = v.lane != v.target_lane;
    if (t.segments.empty() || t.segments.back().lane != v.lane || t.segments.back().lateral != lateral) {
      Segment s{v.lane, lateral, {}};
      if (!t.segments.empty()) s.points.push_back(t.segments.back().points.back());
      t.segments.push_back(std::move(s));
    }
    t.segments.back().points.push_back(point_of(v));
  }
  return t;
}

/// The negotiation windows of one merging vehicle: from each request until a reject, the vehicle's next status, or
/// the end of the feedback window, whichever is first. With the addressee of each.
struct Negotiation {
  Time from{};
  Time to{};
  VehicleId f2;
};

std::vector<Negotiation> negotiation_windows(const Trace& trace, const VehicleId& merging) {
  std::vector<const MergeRequest*> requests;
  std::vector<const MergeResponse*> answers;
  std::vector<Time> statuses;
  for (const auto& entry : trace.entries) {
    if (const auto* r = std::get_if<MergeRequest>(&entry.second); r && r->from == merging) requests.push_back(r);
    if (const auto* a = std::get_if<MergeResponse>(&entry.second); a && a->to == merging) answers.push_back(a);
    if (const auto* s = std::get_if<MergeStatus>(&entry.second); s && s->vehicle == merging) {
      statuses.push_back(s->stamp);
    }
  }
  std::vector<Negotiation> windows;
  for (const MergeRequest* r : requests) {
    // Saturated: a trace's times and window are any non-negative int64, and their sum must not overflow.
    const Duration window = trace.header.params.feedback_window;
    Time end = r->sent_at > Time::max() - window ? Time::max() : r->sent_at + window;
    // A reject ends the negotiation; after a consent it lasts until the lane change starts (a status).
    for (const MergeResponse* a : answers) {
      if (a->from == r->to && a->request_id == r->request_id && a->sent_at >= r->sent_at &&
          a->decision == Decision::reject) {
        end = std::min(end, a->sent_at);
      }
    }
    for (const Time s : statuses) {
      if (s > r->sent_at) end = std::min(end, s);
    }
    windows.push_back(Negotiation{r->sent_at, end, r->to});
  }
  return windows;
}

/// The bands of one merging vehicle over its negotiation windows and lateral moves.
std::vector<Band> bands_of(const Trace& trace, const TraceVehicle& m, const StatesById& by_id,
                           const StatesByStamp& by_stamp) {
  const Params& p = trace.header.params;
  std::vector<Band> bands;
  const auto own = by_id.find(m.id);
  if (own == by_id.end()) return bands;
  const std::vector<Negotiation> windows = negotiation_windows(trace, m.id);
  Time previous{-1};
  for (const auto& [t, ego] : own->second) {
    const Negotiation* window = nullptr;
    for (const Negotiation& w : windows) {
      if (t >= w.from && t <= w.to) window = &w;
    }
    const bool lateral = ego.lane != ego.target_lane;
    if (!window && !lateral) continue;
    // f2: the vehicle asked while negotiating, else the nearest follower in the target lane (Fig 2).
    const VehicleState* f2 = nullptr;
    if (window) f2 = state_at(by_id, window->f2, t);
    if (!f2) {
      Perception perceived;
      if (const auto at = by_stamp.find(t); at != by_stamp.end()) {
        for (const VehicleState* v : at->second) {
          if (v->id != m.id) perceived[v->id] = Perceived{*v, false};
        }
      }
      const Neighbours n = find_neighbours(ego, m.lane, m.target_lane, perceived, p.search_horizon_m);
      if (n.f2) f2 = state_at(by_id, n.f2->state.id, t);
    }
    if (!f2) continue;
    const auto forbidden = forbidden_f2(ego.speed_mps, f2->speed_mps, p);
    const auto boundary = negotiable_boundary_f2(ego.speed_mps, f2->speed_mps, p);
    if (!forbidden || !boundary) continue;
    // Within 1.5 steps of the previous band; written so that a trace's step (any positive int64) cannot overflow.
    const bool contiguous =
        !bands.empty() && bands.back().f2 == f2->id && t - previous - trace.header.step <= trace.header.step / 2;
    if (!contiguous) bands.push_back(Band{m.id, f2->id, {}});
    const double base = f2->position_m + p.vehicle_length_m;
    bands.back().rows.push_back(
        BandRow{to_seconds(t), base, base + *forbidden, base + std::max(*boundary, *forbidden)});
    previous = t;
  }
  return bands;
}

std::string status_label(const MergeStatus& s) {
  std::string label = std::string(to_string(s.phase));
  if (s.reason != StatusReason::none) label += std::string(" (") + to_string(s.reason) + ")";
  return label;
}

/// Requests, answers and statuses as points on the lines of whoever sent them.
void add_markers(const Trace& trace, const StatesById& by_id, Scene& scene) {
  std::set<VehicleId> named;
  for (const auto& entry : trace.entries) {
    const Message& m = entry.second;
    if (const auto* r = std::get_if<MergeRequest>(&m)) {
      if (const auto* v = state_at(by_id, r->from, r->sent_at)) {
        scene.requests.push_back(
            Marker{Point{to_seconds(r->sent_at), v->position_m}, "#" + std::to_string(r->request_id)});
      }
      const auto* f2 = state_at(by_id, r->to, r->sent_at);
      if (f2 && named.insert(r->to).second) {
        scene.names.push_back(Marker{Point{to_seconds(r->sent_at), f2->position_m}, r->to + " (f2)"});
      }
    } else if (const auto* a = std::get_if<MergeResponse>(&m)) {
      if (const auto* v = state_at(by_id, a->from, a->sent_at)) {
        Marker marker{Point{to_seconds(a->sent_at), v->position_m}, a->from};
        (a->decision == Decision::consent ? scene.consents : scene.rejects).push_back(marker);
      }
    } else if (const auto* s = std::get_if<MergeStatus>(&m)) {
      if (const auto* v = state_at(by_id, s->vehicle, s->stamp)) {
        scene.statuses.push_back(StatusMarker{Point{to_seconds(s->stamp), v->position_m}, s->phase, status_label(*s)});
      }
    }
  }
}

std::string seconds(double t_s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", t_s);
  return buf;
}

/// The close-up: see Scene::close_up.
std::optional<Window> close_up_of(const Scene& scene, const std::set<VehicleId>& merging) {
  if (merging.empty() || (scene.statuses.empty() && scene.requests.empty())) return std::nullopt;
  Window w;
  // The lane change to show: the one that completed, else the last one that ended (returned, aborted), else the last
  // one started. It runs from its started status to the status that ended it (or the end of the data).
  const StatusMarker* chosen = nullptr;
  const StatusMarker* chosen_end = nullptr;
  int chosen_rank = -1;
  for (std::size_t i = 0; i < scene.statuses.size(); ++i) {
    if (scene.statuses[i].phase != MergePhase::started) continue;
    const StatusMarker* end = nullptr;
    for (std::size_t j = i + 1; j < scene.statuses.size() && !end; ++j) {
      if (scene.statuses[j].phase != MergePhase::started) end = &scene.statuses[j];
    }
    const int rank = !end ? 0 : end->phase == MergePhase::completed ? 2 : 1;
    if (rank >= chosen_rank) {
      chosen = &scene.statuses[i];
      chosen_end = end;
      chosen_rank = rank;
    }
  }
  if (chosen) {
    w.t_min_s = chosen->at.t_s - close_up_before_s;
    w.t_max_s = (chosen_end ? chosen_end->at.t_s : scene.data_end_s) + close_up_after_s;
    w.title = "close-up: lane change started at " + seconds(chosen->at.t_s) + " s, " +
              (chosen_end ? chosen_end->label + " at " + seconds(chosen_end->at.t_s) + " s" : "unfinished");
  } else {
    w.title = "close-up: the last request";
    const double t = scene.requests.empty() ? scene.statuses.back().at.t_s : scene.requests.back().at.t_s;
    w.t_min_s = t - close_up_before_s;
    w.t_max_s = t + close_up_before_s + close_up_after_s;
  }
  w.t_min_s = std::max(w.t_min_s, scene.overview.t_min_s);
  w.t_max_s = std::min(w.t_max_s, scene.data_end_s + 0.5);
  bool first = true;
  auto include = [&](double x) {
    w.x_min_m = first ? x : std::min(w.x_min_m, x);
    w.x_max_m = first ? x : std::max(w.x_max_m, x);
    first = false;
  };
  for (const Track& t : scene.tracks) {
    if (!merging.count(t.id)) continue;
    for (const Segment& s : t.segments) {
      for (const Point& p : s.points) {
        if (p.t_s >= w.t_min_s && p.t_s <= w.t_max_s) include(p.x_m);
      }
    }
  }
  for (const Band& b : scene.bands) {
    for (const BandRow& r : b.rows) {
      if (r.t_s < w.t_min_s || r.t_s > w.t_max_s) continue;
      include(r.base_m - 10.0);
      include(r.negotiable_top_m);
    }
  }
  if (first) return std::nullopt;
  const double margin = std::max(20.0, 0.08 * (w.x_max_m - w.x_min_m));
  w.x_min_m -= margin;
  w.x_max_m += margin;
  if (w.t_max_s - w.t_min_s < 1.0) w.t_max_s = w.t_min_s + 1.0;
  return w;
}

}  // namespace

std::optional<Scene> build_scene(const Trace& trace) {
  StatesById by_id;
  for (const auto& entry : trace.entries) {
    if (const auto* v = std::get_if<VehicleState>(&entry.second)) by_id[v->id][v->stamp] = *v;
  }
  if (by_id.empty()) return std::nullopt;
  StatesByStamp by_stamp;
  for (const auto& [id, states] : by_id) {
    for (const auto& [t, v] : states) by_stamp[t].push_back(&v);
  }

  Scene scene;
  std::vector<const TraceVehicle*> merging;
  for (const TraceVehicle& v : trace.header.vehicles) {
    if (v.role == "merging" && by_id.count(v.id)) merging.push_back(&v);
  }
  if (!merging.empty()) {
    scene.origin_lane = merging.front()->lane;
    scene.target_lane = merging.front()->target_lane;
  }

  // The window: every state's time; the merging vehicles' positions with a margin (all positions without them).
  std::set<VehicleId> merging_ids;
  for (const TraceVehicle* m : merging) merging_ids.insert(m->id);
  Window& w = scene.overview;
  w.title = "overview";
  w.t_min_s = to_seconds(by_stamp.begin()->first);
  scene.data_end_s = to_seconds(by_stamp.rbegin()->first);
  w.t_max_s = std::max(scene.data_end_s, w.t_min_s + 1.0);
  w.t_max_s += 0.03 * (w.t_max_s - w.t_min_s);  // room for the last status's label
  bool first = true;
  for (const auto& [id, states] : by_id) {
    if (!merging_ids.empty() && !merging_ids.count(id)) continue;
    for (const auto& [t, v] : states) {
      w.x_min_m = first ? v.position_m : std::min(w.x_min_m, v.position_m);
      w.x_max_m = first ? v.position_m : std::max(w.x_max_m, v.position_m);
      first = false;
    }
  }
  if (!merging.empty()) {
    w.x_min_m -= window_margin_m;
    w.x_max_m += window_margin_m;
  }

  for (const auto& [id, states] : by_id) {
    if (merging_ids.count(id)) continue;
    const bool visible = std::any_of(states.begin(), states.end(), [&w](const auto& s) {
      return s.second.position_m >= w.x_min_m && s.second.position_m <= w.x_max_m;
    });
    if (visible) scene.tracks.push_back(track_of(id, states, false));
  }
  for (const TraceVehicle* m : merging) {
    scene.tracks.push_back(track_of(m->id, by_id.at(m->id), true));
    // Its name a third of the way along its line, where no request or status marker crowds it.
    const auto& own = by_id.at(m->id);
    const Time named_at = own.begin()->first + (own.rbegin()->first - own.begin()->first) / 3;
    scene.names.push_back(Marker{point_of(own.lower_bound(named_at)->second), m->id + " (merging)"});
    for (Band& b : bands_of(trace, *m, by_id, by_stamp)) scene.bands.push_back(std::move(b));
  }
  for (const Track& t : scene.tracks) {
    for (const Segment& s : t.segments) scene.lanes.insert(s.lane);
  }
  add_markers(trace, by_id, scene);
  scene.close_up = close_up_of(scene, merging_ids);
  return scene;
}

}  // namespace row::trace::plot
