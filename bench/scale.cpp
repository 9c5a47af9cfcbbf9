#include "bench/scale.hpp"

#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "bench/histogram.hpp"
#include "bench/monotonic.hpp"
#include "bench/peer_report.hpp"
#include "bench/proc_stats.hpp"
#include "row/transport/segments.hpp"

namespace row::bench {
namespace {

namespace fs = std::filesystem;
using std::chrono::duration;
using std::chrono::duration_cast;
using std::chrono::milliseconds;

/// A scratch folder that is removed with everything in it when this goes out of scope.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "row-bench-scale-XXXXXX").string();
    if (::mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const noexcept { return path_; }

 private:
  fs::path path_;
};

/// @return the contents of `path`, or "" when it cannot be read.
std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// @return the median of `values` (not empty); sorts them.
double median(std::vector<double>& values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2.0;
}

/// @return the CPU seconds each pid has used so far (a pid that is gone counts 0).
std::vector<double> cpu_of(const std::vector<pid_t>& pids) {
  std::vector<double> out;
  for (pid_t p : pids) out.push_back(cpu_seconds(p).value_or(0.0));
  return out;
}

}  // namespace

RoadPlace road_place(int i) noexcept {
  RoadPlace p;
  p.lane = i % 3;
  p.position_m = 30.0 * (i / 3) + 10.0 * p.lane;
  return p;
}

std::vector<int> expected_neighbours(int vehicles, double segment_length_m) {
  std::vector<int> out(static_cast<std::size_t>(std::max(vehicles, 0)), std::max(vehicles - 1, 0));
  if (segment_length_m <= 0.0) return out;
  std::vector<std::int32_t> k;
  for (int i = 0; i < vehicles; ++i) k.push_back(transport::segment_of(road_place(i).position_m, segment_length_m));
  for (int i = 0; i < vehicles; ++i) {
    int n = 0;
    for (int j = 0; j < vehicles; ++j) {
      if (j != i && transport::reads_segment(k[static_cast<std::size_t>(i)], k[static_cast<std::size_t>(j)])) ++n;
    }
    out[static_cast<std::size_t>(i)] = n;
  }
  return out;
}

namespace {

/// Starts the N state peers, each with its report file in `dir`. @return why one could not be started, if so.
std::optional<std::string> start_peers(const ScaleOptions& o, Launcher& launcher, const fs::path& dir,
                                       const std::vector<int>& expected, std::vector<pid_t>& pids,
                                       std::vector<fs::path>& reports) {
  const double limit = o.discovery_bound_s + o.window_s + 30.0;
  std::string error;
  for (int i = 0; i < o.vehicles; ++i) {
    const std::string id = "car" + std::to_string(i);
    reports.push_back(dir / (id + ".json"));
    const RoadPlace place = road_place(i);
    const auto pid = launcher.start_peer(
        id,
        {"--role=state", "--vendor=" + o.vendor, "--domain=" + std::to_string(o.domain), "--id=" + id,
         "--position=" + std::to_string(place.position_m), "--lane=" + std::to_string(place.lane),
         "--segment-length=" + std::to_string(o.segment_length_m),
         "--neighbours=" + std::to_string(expected[static_cast<std::size_t>(i)]), "--limit=" + std::to_string(limit),
         "--report=" + reports.back().string()},
        error);
    if (!pid) return error;
    pids.push_back(*pid);
  }
  return std::nullopt;
}

/// The road's figures: its segments and how many neighbours each vehicle should hear.
void road_figures(const ScaleOptions& o, const std::vector<int>& expected, ScaleResult& r) {
  r.vehicles = o.vehicles;
  r.segment_length_m = o.segment_length_m;
  if (o.segment_length_m > 0.0) {
    const std::int32_t first = transport::segment_of(road_place(0).position_m, o.segment_length_m);
    const std::int32_t last = transport::segment_of(road_place(o.vehicles - 1).position_m, o.segment_length_m);
    r.segments = last - first + 1;
  }
  r.neighbours_min = *std::min_element(expected.begin(), expected.end());
  r.neighbours_max = *std::max_element(expected.begin(), expected.end());
  double sum = 0.0;
  for (int n : expected) sum += n;
  r.neighbours_mean = sum / static_cast<double>(expected.size());
}

/// Discovery: every process writes <report>.heard once it holds a state of every other. Fills heard_all and, when
/// all heard, discovery_s. @return why the run cannot go on, if so.
std::optional<std::string> await_discovery(const ScaleOptions& o, Launcher& launcher, const std::atomic<bool>& stop,
                                           Time start, const std::vector<fs::path>& reports, ScaleResult& r) {
  const Time give_up = start + duration_cast<Duration>(duration<double>(o.discovery_bound_s));
  int heard = 0;
  while (heard < o.vehicles && monotonic_now() < give_up && !stop.load()) {
    std::this_thread::sleep_for(milliseconds{100});
    heard = static_cast<int>(std::count_if(reports.begin(), reports.end(),
                                           [](const fs::path& p) { return fs::exists(p.string() + ".heard"); }));
    if (const auto gone = launcher.exited(); !gone.empty()) return "vehicle " + gone.front() + " during discovery";
  }
  r.heard_all = heard;
  if (heard == o.vehicles) {
    Time latest{};
    for (const auto& p : reports) {
      std::istringstream marker(read_text(p.string() + ".heard"));
      long long ns = 0;
      marker >> ns;
      latest = std::max(latest, Time{ns});
    }
    r.discovery_s = duration<double>(latest - start).count();
  }
  return std::nullopt;
}

/// The window: CPU of the N processes, and their resident memory at its end. @return why it was void, if so.
std::optional<std::string> measure_window(const ScaleOptions& o, Launcher& launcher, const std::atomic<bool>& stop,
                                          const std::vector<pid_t>& pids, ScaleResult& r) {
  const std::vector<double> cpu_before = cpu_of(pids);
  const Time window_start = monotonic_now();
  const Time window_end = window_start + duration_cast<Duration>(duration<double>(o.window_s));
  while (monotonic_now() < window_end && !stop.load()) std::this_thread::sleep_for(milliseconds{100});
  const double window = duration<double>(monotonic_now() - window_start).count();
  const std::vector<double> cpu_after = cpu_of(pids);
  std::vector<double> rss, pss;
  for (pid_t p : pids) {
    if (const auto mib = resident_mib(p)) rss.push_back(*mib);
    if (const auto mib = proportional_mib(p)) pss.push_back(*mib);
  }
  if (const auto gone = launcher.exited(); !gone.empty()) return "vehicle " + gone.front() + " during the window";
  double cpu = 0.0;
  for (std::size_t i = 0; i < pids.size(); ++i) cpu += cpu_after[i] - cpu_before[i];
  r.cpu_percent_host = 100.0 * cpu / (window * online_cpus());
  if (!rss.empty()) {
    r.rss_mb_max = *std::max_element(rss.begin(), rss.end());
    r.rss_mb_median = median(rss);
  }
  if (!pss.empty()) r.pss_mb_median = median(pss);
  return std::nullopt;
}

/// The peers' reports, written at their SIGTERM: state ages and refusals.
void read_reports(const std::vector<fs::path>& reports, ScaleResult& r) {
  Histogram ages(age_bin_us, age_bins);
  for (const auto& p : reports) {
    const auto report = parse_peer_report(read_text(p));
    if (!report) {  // one slow process at N = 100 must not void what the others measured
      ++r.reports_missing;
      continue;
    }
    for (const auto& [index, n] : report->ages.bins()) ages.add_bin(index, n);
    r.refused += report->refused;
  }
  r.state_age_p99_ms = static_cast<double>(ages.quantile_us(0.99)) / 1000.0;
  r.state_age_max_ms = static_cast<double>(ages.quantile_us(1.0)) / 1000.0;
}

}  // namespace

std::variant<ScaleResult, std::string> run_scale(const ScaleOptions& o, Launcher& launcher,
                                                 const std::atomic<bool>& stop) {
  if (o.vehicles < 2) return std::string{"--vehicles must be at least 2"};
  ScratchDir dir;
  if (dir.path().empty()) return std::string{"cannot make a scratch folder in the temporary directory"};
  const Time start = monotonic_now();
  std::vector<pid_t> pids;
  std::vector<fs::path> reports;
  const std::vector<int> expected = expected_neighbours(o.vehicles, o.segment_length_m);
  if (auto error = start_peers(o, launcher, dir.path(), expected, pids, reports)) return *error;
  ScaleResult r;
  if (auto error = await_discovery(o, launcher, stop, start, reports, r)) return *error;
  road_figures(o, expected, r);
  if (auto error = measure_window(o, launcher, stop, pids, r)) return *error;
  launcher.stop_all();  // SIGTERM: each writes its report
  read_reports(reports, r);
  return r;
}

}  // namespace row::bench
