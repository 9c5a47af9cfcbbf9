// row trace summary|blame|plot FILE: what a trace file says (docs/trace.md).

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "children.hpp"
#include "commands.hpp"
#include "row/trace/plot.hpp"
#include "row/trace/summary.hpp"
#include "row/trace/trace.hpp"

namespace row::cli {
namespace {

/// How long gnuplot may take to draw one figure.
constexpr std::chrono::milliseconds gnuplot_bound{120000};

namespace fs = std::filesystem;

constexpr int exit_ok = 0;
constexpr int exit_failed = 1;    // the plot could not be drawn
constexpr int exit_bad_file = 2;  // unreadable or not a trace

/// @return the text `read` made of the trace at `path` (streamed), or std::nullopt after telling the user why not.
std::optional<std::string> text_of(const char* command, const std::string& path,
                                   std::variant<std::string, trace::TraceError> read) {
  if (auto* error = std::get_if<trace::TraceError>(&read)) {
    std::cerr << "row trace " << command << ": " << path << ": " << trace::to_string(*error) << '\n';
    return std::nullopt;
  }
  return std::get<std::string>(std::move(read));
}

/// @return the trace at `path`, or std::nullopt after telling the user why not.
std::optional<trace::Trace> load(const char* command, const std::string& path) {
  auto read = trace::read_trace(path);
  if (auto* error = std::get_if<trace::TraceError>(&read)) {
    std::cerr << "row trace " << command << ": " << path << ": " << trace::to_string(*error) << '\n';
    return std::nullopt;
  }
  return std::get<trace::Trace>(std::move(read));
}

/// A directory of its own under the system's temporary directory, removed when this goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::error_code ec;
    std::string pattern = (fs::temp_directory_path(ec) / "row-trace-plot-XXXXXX").string();
    if (ec) pattern = "/tmp/row-trace-plot-XXXXXX";
    if (::mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

/// @return true when the script and every data file were written.
bool write_files(const std::string& script, const std::string& dir, const trace::PlotFiles& files) {
  if (!(std::ofstream(script) << files.script)) return false;
  for (const auto& f : files.data) {
    if (!(std::ofstream(dir + "/" + f.name) << f.content)) return false;
  }
  return true;
}

int plot(const std::string& file, std::string out) {
  const auto t = load("plot", file);
  if (!t) return exit_bad_file;
  if (out.empty()) out = fs::path(file).replace_extension(".png").string();
  std::error_code same_ec;
  if (out == file || fs::equivalent(out, file, same_ec)) {
    std::cerr << "row trace plot: the image " << out << " would overwrite the trace; choose another --out\n";
    return exit_failed;
  }
  TempDir dir;
  if (dir.path().empty()) {
    std::cerr << "row trace plot: cannot create a temporary directory: " << std::strerror(errno) << '\n';
    return exit_failed;
  }
  trace::PlotOptions options;
  options.png_path = out;
  options.data_dir = dir.path();
  auto made = trace::time_space_plot(*t, options);
  if (auto* why = std::get_if<std::string>(&made)) {
    std::cerr << "row trace plot: " << file << ": " << *why << '\n';
    return exit_failed;
  }
  const std::string script = dir.path() + "/plot.gp";
  if (!write_files(script, dir.path(), std::get<trace::PlotFiles>(made))) {
    std::cerr << "row trace plot: cannot write the plot's files in " << dir.path() << '\n';
    return exit_failed;
  }
  std::error_code ec;
  fs::remove(out, ec);
  if (auto why = run_gnuplot(script, dir.path() + "/gnuplot.log", gnuplot_bound)) {
    std::cerr << "row trace plot: " << *why << '\n';
    return exit_failed;
  }
  const auto size = fs::file_size(out, ec);
  if (ec || size == 0) {
    std::cerr << "row trace plot: gnuplot wrote no image to " << out << '\n';
    return exit_failed;
  }
  std::cout << "wrote " << out << " (" << size << " bytes)\n";
  return exit_ok;
}

}  // namespace

void add_trace(CLI::App& app, Context& context) {
  CLI::App* cmd = app.add_subcommand("trace", "Read a trace file: summary, blame, time-space plot (docs/trace.md)");
  cmd->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();

  CLI::App* summary =
      cmd->add_subcommand("summary", "Header, vehicles, counts per topic, each lane change, events, digest");
  summary->add_option("FILE", *file, "a trace file")->required();
  summary->callback([file, &context] {
    // An incomplete trace (a fleet killed mid-run) is summarised as far as it goes, and still refused: its reason
    // on stderr, exit 2.
    const auto s = trace::summarize_file(*file);
    std::cout << s.text;
    if (s.error) {
      std::cout.flush();
      std::cerr << "row trace summary: " << *file << ": " << trace::to_string(*s.error) << '\n';
      context.exit_code = exit_bad_file;
      return;
    }
    context.exit_code = exit_ok;
  });

  CLI::App* blame =
      cmd->add_subcommand("blame", "Collisions and violations in time order: who broke the right-of-way first");
  blame->add_option("FILE", *file, "a trace file")->required();
  blame->callback([file, &context] {
    const auto text = text_of("blame", *file, trace::blame_text_of_file(*file));
    if (!text) {
      context.exit_code = exit_bad_file;
      return;
    }
    std::cout << *text;
    context.exit_code = exit_ok;
  });

  CLI::App* plot_cmd = cmd->add_subcommand("plot", "Draw the time-space diagram with gnuplot into a PNG");
  plot_cmd->add_option("FILE", *file, "a trace file")->required();
  plot_cmd->add_option("--out", *out, "the PNG to write (default: FILE with .png)");
  plot_cmd->callback([file, out, &context] { context.exit_code = plot(*file, *out); });
}

}  // namespace row::cli
