#pragma once
/// @file
/// @brief How the benchmarks start their child processes: injected, so that the bench library starts nothing by
/// itself (`row bench` passes one that spawns `row bench peer ...` and ends every child by its pid).

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace row::bench {

class Launcher {
 public:
  virtual ~Launcher() = default;
  /// @brief Starts `row bench peer` with `peer_args` (e.g. {"--role=state", "--id=bg0", ...}) as a process named
  /// `name`. @return its pid, or nullopt with `error` saying why.
  virtual std::optional<pid_t> start_peer(const std::string& name, const std::vector<std::string>& peer_args,
                                          std::string& error) = 0;
  /// @brief Ends every child still running (SIGTERM, then SIGKILL after a bounded grace) and reaps them all.
  virtual void stop_all() = 0;
  /// @return the names of children that have exited by themselves since the last call (a peer that failed).
  virtual std::vector<std::string> exited() = 0;
};

}  // namespace row::bench
