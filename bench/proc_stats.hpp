#pragma once
/// @file
/// @brief What /proc says about a process: resident memory and CPU time consumed. Linux only.

#include <sys/types.h>

#include <optional>

namespace row::bench {

/// @return the resident set of `pid` in MiB (VmRSS of /proc/PID/status), or nullopt when it is gone.
std::optional<double> resident_mib(pid_t pid);
/// @return the proportional set size of `pid` in MiB (Pss of /proc/PID/smaps_rollup: shared pages divided among
///         the processes that map them), or nullopt when it is gone.
std::optional<double> proportional_mib(pid_t pid);
/// @return the CPU time `pid` has used, user + system, in seconds (/proc/PID/stat), or nullopt when it is gone.
std::optional<double> cpu_seconds(pid_t pid);
/// @return the host's 1-minute load average (/proc/loadavg), or nullopt when unreadable.
std::optional<double> load_average_1m();
/// @return the number of online processors (the host's capacity for CPU shares).
int online_cpus();

}  // namespace row::bench
