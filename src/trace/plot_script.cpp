// time_space_plot: a Scene into gnuplot data files and a script.
#include <cstdio>
#include <map>
#include <sstream>

#include "plot_scene.hpp"
#include "row/trace/plot.hpp"
#include "row/trace/summary.hpp"

namespace row::trace {
namespace {

using plot::Scene;

const char* lane_colour(LaneIndex lane, bool merging) {
  switch (lane) {
    case 0: return merging ? "#145214" : "#2ca02c";
    case 1: return merging ? "#0b3a6e" : "#1f77b4";
    case 2: return merging ? "#a34700" : "#ff7f0e";
    case 3: return merging ? "#4b2c6e" : "#9467bd";
    default: return merging ? "#404040" : "#8c8c8c";
  }
}

/// A gnuplot single-quoted string: no escapes but '' for '.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

/// A gnuplot double-quoted string: backslash escapes, so a newline can be written as \n.
std::string double_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n') {
      out += "\\n";
    } else {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
  }
  return out + "\"";
}

std::string number(double x) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

std::string lane_name(const Scene& s, LaneIndex lane) {
  std::string name = "L" + std::to_string(lane);
  if (s.origin_lane == lane) name += " (origin lane)";
  if (s.target_lane == lane) name += " (target lane)";
  return name;
}

/// One thing drawn: where its data comes from (a file, with `for`/`index`/`using`), how it looks, and its legend
/// entry (empty: none).
struct Layer {
  std::string source;
  std::string style;
  std::string title;
};

/// The layers and their data files, in drawing order (bands first, markers last).
struct Layers {
  std::vector<Layer> layers;
  std::vector<PlotFile> files;
  std::string dir;

  /// Adds a data file; @return its quoted path for the script.
  std::string file(const std::string& name, std::string content) {
    files.push_back(PlotFile{name, std::move(content)});
    return quoted(dir + "/" + name);
  }
};

std::string point_line(const plot::Point& p) { return number(p.t_s) + " " + number(p.x_m) + "\n"; }

std::string markers_file(const std::vector<plot::Marker>& markers) {
  std::string out;
  for (const auto& m : markers) out += number(m.at.t_s) + " " + number(m.at.x_m) + " \"" + m.label + "\"\n";
  return out;
}

/// Line segments by kind ("traffic_lane2", "merging_lateral", ...): one file each, segments apart by blank lines.
std::map<std::string, std::string> segment_files(const Scene& scene) {
  std::map<std::string, std::string> files;
  for (const auto& track : scene.tracks) {
    for (const auto& segment : track.segments) {
      const std::string name = std::string(track.merging ? "merging_" : "traffic_") +
                               (segment.lateral ? "lateral" : "lane" + std::to_string(segment.lane));
      std::string& f = files[name];
      if (!f.empty()) f += "\n";
      for (const auto& p : segment.points) f += point_line(p);
    }
  }
  return files;
}

void add_bands(const Scene& scene, Layers& out) {
  if (scene.bands.empty()) return;
  std::string rows;
  for (const auto& band : scene.bands) {
    if (!rows.empty()) rows += "\n\n";  // one gnuplot index per band
    for (const auto& r : band.rows) {
      rows += number(r.t_s) + " " + number(r.base_m) + " " + number(r.forbidden_top_m) + " " +
              number(r.negotiable_top_m) + "\n";
    }
  }
  const std::string loop = "for [i=0:" + std::to_string(scene.bands.size() - 1) + "] " + out.file("bands.dat", rows);
  out.layers.push_back({loop + " index i using 1:3:4",
                        "with filledcurves fc rgb '#e6b800' fs transparent solid 0.35 noborder",
                        "N(f2,ego): f2's negotiable area (Eq 7 - Eq 6)"});
  out.layers.push_back({loop + " index i using 1:2:3",
                        "with filledcurves fc rgb '#d62728' fs transparent solid 0.35 noborder",
                        "F(f2,ego): f2's forbidden area (Eq 6)"});
}

void add_lines(const Scene& scene, Layers& out) {
  auto files = segment_files(scene);
  for (const bool merging : {false, true}) {
    const std::string kind = merging ? "merging_" : "traffic_";
    const std::string width = merging ? "lw 4" : "lw 1.3";
    for (const LaneIndex lane : scene.lanes) {
      const auto it = files.find(kind + "lane" + std::to_string(lane));
      if (it == files.end()) continue;
      out.layers.push_back({out.file(it->first + ".dat", it->second),
                            "with lines " + width + " lc rgb '" + lane_colour(lane, merging) + "'",
                            (merging ? "merging vehicle in " : "traffic in ") + lane_name(scene, lane)});
    }
    const auto it = files.find(kind + "lateral");
    if (it == files.end()) continue;
    out.layers.push_back({out.file(it->first + ".dat", it->second),
                          "with lines " + width + " lc rgb '" + (merging ? "black" : "#8c564b") + "'",
                          merging ? "merging vehicle moving sideways (in both lanes, A4)" : "traffic changing lanes"});
  }
}

void add_markers(const Scene& scene, Layers& out) {
  if (!scene.requests.empty()) {
    const std::string file = out.file("requests.dat", markers_file(scene.requests));
    out.layers.push_back({file + " using 1:2", "with points pt 9 ps 1.8 lc rgb 'black'", "MergeRequest #id to f2"});
    out.layers.push_back({file + " using 1:2:3", "with labels offset 0,1.1 font ',9'", ""});
  }
  if (!scene.consents.empty()) {
    out.layers.push_back({out.file("consents.dat", markers_file(scene.consents)) + " using 1:2",
                          "with points pt 7 ps 1.8 lc rgb '#1a9641'", "consent from f2"});
  }
  if (!scene.rejects.empty()) {
    out.layers.push_back({out.file("rejects.dat", markers_file(scene.rejects)) + " using 1:2",
                          "with points pt 2 ps 2.0 lw 3 lc rgb '#d7191c'", "reject from f2"});
  }
  if (!scene.statuses.empty()) {
    std::string rows;
    for (const auto& st : scene.statuses) rows += point_line(st.at);
    out.layers.push_back({out.file("statuses.dat", rows) + " using 1:2", "with points pt 5 ps 1.5 lc rgb '#333333'",
                          "MergeStatus (phase written along the dashed line)"});
  }
}

std::string title_of(const Trace& trace) {
  const TraceHeader& h = trace.header;
  std::string title = "Time-space diagram: scenario " + (h.scenario.empty() ? std::string("-") : h.scenario) +
                      ", seed " + std::to_string(h.seed) + ", vendor " + (h.vendor.empty() ? "-" : h.vendor);
  for (const MergeSummary& m : summarize(trace).merges) {
    title += "\n" + m.vehicle + ": ";
    for (const TraceVehicle& v : h.vehicles) {
      if (v.id != m.vehicle) continue;
      title +=
          "L" + std::to_string(v.lane) + " -> L" + std::to_string(v.target_lane) + ", strategy " + v.strategy + ", ";
    }
    title += m.outcome;
    if (m.completed_at) title += " at " + seconds_text(*m.completed_at) + " s";
    title += "; requests " + std::to_string(m.requests) + ", consents " + std::to_string(m.consents) + ", rejects " +
             std::to_string(m.rejects) + ", timed out " + std::to_string(m.timed_out);
  }
  return title;
}

std::string range(const char* axis, double lo, double hi) {
  return std::string("set ") + axis + "range [" + number(lo) + ":" + number(hi) + "]\n";
}

/// Markers shared by both panels: a dashed line and a label per status, names beside their lines.
std::string annotations(const Scene& scene) {
  std::ostringstream s;
  int n = 1;
  for (const auto& st : scene.statuses) {
    s << "set arrow " << n++ << " from first " << number(st.at.t_s) << ", graph 0 to first " << number(st.at.t_s)
      << ", graph 1 nohead dt 2 lw 1.5 lc rgb '#555555' back\n";
  }
  n = 1;
  for (const auto& st : scene.statuses) {
    s << "set label " << n++ << " " << quoted("lane change " + st.label + ", " + number(st.at.t_s) + " s")
      << " at first " << number(st.at.t_s) << ", graph 0.985 rotate by 90 right offset -0.9,0 font ',10' "
      << "tc rgb '#222222' front\n";
  }
  for (const auto& name : scene.names) {
    s << "set label " << n++ << " " << quoted(name.label) << " at first " << number(name.at.t_s) << ", first "
      << number(name.at.x_m) << " offset 0.6,-1.0 font ',11' tc rgb 'black' front\n";
  }
  return s.str();
}

/// @return a plot command drawing every layer, without legend entries.
std::string data_plot(const std::vector<Layer>& layers) {
  std::string s = "plot ";
  for (std::size_t i = 0; i < layers.size(); ++i) {
    s += (i ? ", \\\n     " : "") + layers[i].source + " " + layers[i].style + " notitle";
  }
  return s + "\n";
}

/// @return a plot command drawing only the legend entries (NaN data), for the legend panel.
std::string legend_plot(const std::vector<Layer>& layers) {
  std::string s = "plot ";
  bool first = true;
  for (const Layer& l : layers) {
    if (l.title.empty()) continue;
    s += (first ? "" : ", \\\n     ") + std::string("NaN ") + l.style + " title " + quoted(l.title);
    first = false;
  }
  return s + "\n";
}

/// The whole script: the overview on the left, the close-up of one lane change on the right (when there is
/// one), the legend below both.
std::string script(const Trace& trace, const Scene& scene, const PlotOptions& options, const Layers& layers) {
  std::ostringstream s;
  s << "# row trace plot: a time-space diagram (docs/trace.md)\n"
    << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
    << "  set terminal pngcairo size " << options.width_px << "," << options.height_px << " noenhanced font 'Sans,12'\n"
    << "} else {\n"
    << "  set terminal png size " << options.width_px << "," << options.height_px << " noenhanced\n"
    << "}\n"
    << "set output " << quoted(options.png_path) << "\n"
    << "set multiplot title " << double_quoted(title_of(trace)) << " font ',14'\n"
    << "set xlabel 'time t [s]'\n"
    << "set ylabel 'position x of the front bumper [m]'\n"
    << "set mxtics 5\nset mytics 5\n"
    << "set grid xtics ytics mxtics mytics lc rgb '#dddddd' lw 1, lc rgb '#f0f0f0' lw 1\n"
    << "set tmargin at screen 0.88\nset bmargin at screen 0.26\n"
    << "unset key\n"
    << annotations(scene);
  const bool two = scene.close_up.has_value();
  s << "set lmargin at screen 0.06\nset rmargin at screen " << (two ? "0.55" : "0.98") << "\n"
    << "set title " << quoted(scene.overview.title) << "\n"
    << range("x", scene.overview.t_min_s, scene.overview.t_max_s)
    << range("y", scene.overview.x_min_m, scene.overview.x_max_m) << data_plot(layers.layers);
  if (two) {
    const auto& w = *scene.close_up;
    s << "set lmargin at screen 0.62\nset rmargin at screen 0.98\n"
      << "set title " << quoted(w.title) << "\n"
      << range("x", w.t_min_s, w.t_max_s) << range("y", w.x_min_m, w.x_max_m) << "set mxtics 2\n"
      << data_plot(layers.layers);
  }
  s << "# the legend, below both panels\n"
    << "set lmargin at screen 0.02\nset rmargin at screen 0.98\nset tmargin at screen 0.17\n"
    << "set bmargin at screen 0.01\n"
    << "unset title\nunset xlabel\nunset ylabel\nunset tics\nunset grid\nunset border\nunset arrow\nunset label\n"
    << "set xrange [0:1]\nset yrange [0:1]\n"
    << "set key inside center center horizontal maxrows 4 width 1 spacing 1.4 box lc rgb '#999999' font ',11'\n"
    << "set label 1 'Bands: the areas f2 owns ahead of it while the merging vehicle negotiates or moves sideways, "
       "drawn "
       "one vehicle length ahead of f2''s front bumper (a front-bumper line inside a band = a rear bumper inside the "
       "area).' "
       "at screen 0.5, 0.015 center font ',10' tc rgb '#444444'\n"
    << legend_plot(layers.layers) << "unset multiplot\nunset output\n";
  return s.str();
}

}  // namespace

std::variant<PlotFiles, std::string> time_space_plot(const Trace& trace, const PlotOptions& options) {
  const auto built = plot::build_scene(trace);
  if (!built) return std::string("the trace holds no vehicle state: nothing to draw");
  Layers layers;
  layers.dir = options.data_dir.empty() ? std::string(".") : options.data_dir;
  add_bands(*built, layers);
  add_lines(*built, layers);
  add_markers(*built, layers);
  PlotFiles out;
  out.script = script(trace, *built, options, layers);
  out.data = std::move(layers.files);
  return out;
}

}  // namespace row::trace
