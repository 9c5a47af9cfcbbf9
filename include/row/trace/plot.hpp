#pragma once
/// @file
/// @brief The time-space diagram of a trace (`row trace plot`): a gnuplot script and its data files, as text. Pure:
/// the caller writes the files and runs gnuplot.
///
/// What it draws: x = time (s), y = front-bumper position (m), one line per vehicle coloured by the lane it is in
/// (a lateral move has its own colour: A4, it occupies both lanes), the merging vehicles bold; their requests,
/// f2's answers and their MergeStatus phases marked; and, while a merging vehicle negotiates or moves sideways,
/// F(f2,ego) (Eq 6) and N(f2,ego) (Eq 7 - Eq 6) as shaded bands ahead of its f2. The bands are drawn in
/// front-bumper coordinates (shifted one vehicle length ahead of f2's front bumper), so the merging vehicle's line
/// inside a band means its rear bumper is inside that area.

#include <string>
#include <variant>
#include <vector>

#include "row/trace/trace.hpp"

namespace row::trace {

struct PlotOptions {
  std::string png_path;  ///< the image gnuplot writes
  std::string data_dir;  ///< the directory the caller writes the data files into
  int width_px = 1600;
  int height_px = 1000;
};

/// One data file of the plot: its name within PlotOptions::data_dir and its content.
struct PlotFile {
  std::string name;
  std::string content;
};

struct PlotFiles {
  std::string script;          ///< gnuplot commands: pngcairo when the gnuplot has it, else png
  std::vector<PlotFile> data;  ///< every file the script reads
};

/// @brief Builds the diagram of `trace`.
/// @return the script and its data, or why there is nothing to draw (no vehicle states). Allocates.
std::variant<PlotFiles, std::string> time_space_plot(const Trace& trace, const PlotOptions& options);

}  // namespace row::trace
