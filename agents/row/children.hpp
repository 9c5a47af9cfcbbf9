#pragma once
// The processes `row` starts (a fleet's vehicles, gnuplot): spawned by posix_spawnp, tracked by pid, ended by pid and
// always reaped.
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace row::cli {

struct ChildExit {
  std::string name;
  pid_t pid = 0;
  int code = -1;    ///< exit code, or -1 when killed by a signal
  int signal = 0;   ///< the signal that ended it, or 0
  std::string describe() const;
};

class Children {
 public:
  Children() = default;
  Children(const Children&) = delete;
  Children& operator=(const Children&) = delete;
  /// Ends (SIGTERM, then SIGKILL after a bound) and reaps every child still running.
  ~Children();

  /// Starts argv[0] (a path, or a name looked up in PATH) with `argv`. @return std::nullopt, or an error message.
  std::optional<std::string> spawn(const std::string& name, const std::vector<std::string>& argv);
  /// Reaps children that have exited, without blocking. @return their exits.
  std::vector<ChildExit> poll();
  /// Sends SIGTERM to every running child, waits up to `grace`, then SIGKILLs and reaps the rest.
  std::vector<ChildExit> end_all(std::chrono::milliseconds grace);
  /// Kills (SIGKILL: it may be stopped) and reaps the child named `name`, if it runs. @return its exit.
  std::optional<ChildExit> kill_one(const std::string& name);
  /// Waits up to `limit` for every child to exit by itself; @return the exits seen.
  std::vector<ChildExit> wait_all(std::chrono::milliseconds limit);
  std::size_t running() const noexcept { return running_.size(); }
  std::vector<pid_t> pids() const;

 private:
  struct Running {
    std::string name;
    pid_t pid;
  };
  std::vector<Running> running_;
};

/// The path of the running `row` binary (/proc/self/exe), to start more of itself; "row" if it cannot be read.
std::string self_exe();

/// Runs argv[0] (a path, or a name looked up in PATH) to its end, for at most `bound`; past it the program is ended
/// (SIGTERM, then SIGKILL) and reaped. @return std::nullopt when it exited with code 0, otherwise why not.
std::optional<std::string> run_to_completion(const std::string& name, const std::vector<std::string>& argv,
                                             std::chrono::milliseconds bound);

}  // namespace row::cli
