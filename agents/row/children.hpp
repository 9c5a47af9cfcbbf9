#pragma once
// The processes `row` starts (a fleet's vehicles, bench peers, the conformance kit's IUT, gnuplot): forked and
// exec'd with PR_SET_PDEATHSIG, tracked by pid, ended by pid and always reaped.
#include <spawn.h>
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace row::cli {

struct ChildExit {
  std::string name;
  pid_t pid = 0;
  int code = -1;   ///< exit code, or -1 when killed by a signal
  int signal = 0;  ///< the signal that ended it, or 0
  std::string describe() const;
};

class Children {
 public:
  Children() = default;
  Children(const Children&) = delete;
  Children& operator=(const Children&) = delete;
  /// Ends (SIGTERM, then SIGKILL after a bound) and reaps every child still running.
  ~Children();

  /// @brief Starts argv[0] (a path, or a name looked up in PATH) with `argv`: its standard streams and no other
  /// descriptor of this process (every one from 3 up is closed at exec); its standard error goes to `stderr_path`
  /// (created or truncated) when that is not empty. The child dies with its parent: it gets SIGKILL
  /// (PR_SET_PDEATHSIG) when the *thread* that called spawn() ends, so call it from the main thread (or from a
  /// thread that outlives the child); `row` spawns from its main thread only.
  /// @return std::nullopt, or an error message (no such program, fork or exec failed, `stderr_path` not writable).
  std::optional<std::string> spawn(const std::string& name, const std::vector<std::string>& argv,
                                   const std::string& stderr_path = {});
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

/// Adds to `actions` the closing of every descriptor from 3 up: a child of `row` gets its standard input, output and
/// error (and what `actions` dup2s onto them) and nothing else of its parent: no DDS socket, pipe or file.
void close_inherited(posix_spawn_file_actions_t& actions);

/// The path of the running `row` binary (/proc/self/exe), to start more of itself; "row" if it cannot be read.
std::string self_exe();

/// Runs argv[0] (a path, or a name looked up in PATH) to its end, for at most `bound`; past it the program is ended
/// (SIGTERM, then SIGKILL) and reaped. @return std::nullopt when it exited with code 0, otherwise why not.
std::optional<std::string> run_to_completion(const std::string& name, const std::vector<std::string>& argv,
                                             std::chrono::milliseconds bound, const std::string& stderr_path = {});

/// @brief Runs `gnuplot script` (run_to_completion) with its standard error in `log` (removed afterwards).
/// @return std::nullopt when gnuplot drew the script, otherwise one line: how it ended and the line of its error
/// output that names the error (gnuplot's own is several lines: the command, a caret, the message).
std::optional<std::string> run_gnuplot(const std::string& script, const std::string& log,
                                       std::chrono::milliseconds bound);

/// @return the one line of gnuplot's error output `text` that says what went wrong: the last line that names a
/// script line ("plot.gp" line 3: ...), else the last non-empty line; control characters as '?', at most 300
/// characters. Empty when `text` has no visible character.
std::string gnuplot_error_line(const std::string& text);

}  // namespace row::cli
