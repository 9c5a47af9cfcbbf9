#include "bench/proc_stats.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

namespace row::bench {

namespace {

/// @return the kB value of the line starting with `key` in `file`, in MiB.
std::optional<double> field_mib(const std::string& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) != 0) continue;
    std::istringstream fields(line.substr(key.size()));
    double kib = 0.0;
    if (fields >> kib) return kib / 1024.0;
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> resident_mib(pid_t pid) {
  return field_mib("/proc/" + std::to_string(pid) + "/status", "VmRSS:");
}

std::optional<double> proportional_mib(pid_t pid) {
  return field_mib("/proc/" + std::to_string(pid) + "/smaps_rollup", "Pss:");
}

std::optional<double> cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(in, text)) return std::nullopt;
  // Field 2 (comm) is in parentheses and may hold spaces: count fields from the last ')'.
  const auto close = text.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {  // fields 14 (utime) and 15 (stime), 1-based
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  const long ticks = ::sysconf(_SC_CLK_TCK);
  if (ticks <= 0) return std::nullopt;
  return static_cast<double>(utime + stime) / static_cast<double>(ticks);
}

std::optional<double> load_average_1m() {
  std::ifstream in("/proc/loadavg");
  double load = 0.0;
  if (in >> load) return load;
  return std::nullopt;
}

int online_cpus() {
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

}  // namespace row::bench
