#include "children.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <variant>

#include "row/io/input_file.hpp"

extern char** environ;

#ifndef CLOSE_RANGE_CLOEXEC
#define CLOSE_RANGE_CLOEXEC (1U << 2)  // linux/close_range.h
#endif

namespace row::cli {

std::string ChildExit::describe() const {
  if (signal != 0) return name + " (pid " + std::to_string(pid) + ") was killed by signal " + strsignal(signal);
  return name + " (pid " + std::to_string(pid) + ") exited with code " + std::to_string(code);
}

void close_inherited(posix_spawn_file_actions_t& actions) {
  // glibc >= 2.34: closes every descriptor from 3 up in the child before exec, whatever flags they were opened with
  // (neither DDS vendor opens its sockets close-on-exec).
  posix_spawn_file_actions_addclosefrom_np(&actions, 3);
}

Children::~Children() { end_all(std::chrono::milliseconds{2000}); }

namespace {

/// @return the file `program` names: itself when it holds a '/', else the first executable of that name in $PATH;
///         std::nullopt when there is none. Resolved before fork: the child may call only async-signal-safe code.
std::optional<std::string> resolve_program(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t from = 0;
  while (from <= dirs.size()) {
    const std::size_t to = std::min(dirs.find(':', from), dirs.size());
    const std::string dir = to > from ? dirs.substr(from, to - from) : ".";
    const std::string candidate = dir + "/" + program;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    from = to + 1;
  }
  return std::nullopt;
}

/// In the child between fork and exec (async-signal-safe calls only): every descriptor from 3 up is closed at exec,
/// `report` (close-on-exec already) stays open until then to carry exec's errno back.
void close_inherited_at_exec(int report) {
  if (::close_range(3, ~0U, CLOSE_RANGE_CLOEXEC) == 0) return;
  if (report > 3) ::close_range(3, static_cast<unsigned>(report) - 1, 0);
  ::close_range(static_cast<unsigned>(report) + 1, ~0U, 0);
}

/// In the child: `path` opened onto its standard error (created or truncated), or false.
bool redirect_stderr(const char* path) {
  const int fd = ::open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return false;
  if (fd == 2) return ::fcntl(fd, F_SETFD, 0) == 0;  // keep it open across exec
  const bool ok = ::dup2(fd, 2) == 2;                // dup2's copy is not close-on-exec
  ::close(fd);
  return ok;
}

[[noreturn]] void exec_child(pid_t parent, const char* path, char* const* argv, const char* stderr_path, int report) {
  // Dies with its parent: SIGKILL when the thread that forked exits (for row, its main thread: the process).
  // A parent that died before prctl took effect is no longer the parent: leave at once.
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(127);
  if (stderr_path != nullptr && !redirect_stderr(stderr_path)) {
    const int error = errno;
    [[maybe_unused]] const ssize_t n = ::write(report, &error, sizeof error);
    ::_exit(127);
  }
  close_inherited_at_exec(report);
  ::execve(path, argv, environ);
  const int error = errno;
  [[maybe_unused]] const ssize_t n = ::write(report, &error, sizeof error);
  ::_exit(127);
}

}  // namespace

std::optional<std::string> Children::spawn(const std::string& name, const std::vector<std::string>& argv,
                                           const std::string& stderr_path) {
  if (argv.empty()) return "cannot start " + name + ": no program";
  const auto path = resolve_program(argv[0]);
  if (!path) return "cannot start " + name + ": " + argv[0] + " not found";
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) return "cannot start " + name + ": " + std::strerror(errno);
  const pid_t parent = ::getpid();
  // fork() without the atfork handlers (the raw system call): `row` links libraries that register some, and a
  // handler that takes a lock another thread of this process holds would hang the parent or the child before exec.
  // The child runs only system calls until exec.
  const pid_t pid = static_cast<pid_t>(::syscall(SYS_clone, SIGCHLD, nullptr, nullptr, nullptr, 0));
  if (pid == 0)
    exec_child(parent, path->c_str(), args.data(), stderr_path.empty() ? nullptr : stderr_path.c_str(), report[1]);
  ::close(report[1]);
  if (pid < 0) {
    const int error = errno;
    ::close(report[0]);
    return "cannot start " + name + ": " + std::strerror(error);
  }
  int exec_error = 0;
  ssize_t n = 0;
  while ((n = ::read(report[0], &exec_error, sizeof exec_error)) < 0 && errno == EINTR) {}
  ::close(report[0]);
  if (n > 0) {  // exec failed: the child has left with 127
    ::waitpid(pid, nullptr, 0);
    return "cannot start " + name + ": " + std::strerror(exec_error);
  }
  running_.push_back({name, pid});
  return std::nullopt;
}

std::vector<ChildExit> Children::poll() {
  std::vector<ChildExit> out;
  for (auto it = running_.begin(); it != running_.end();) {
    int status = 0;
    if (::waitpid(it->pid, &status, WNOHANG) == it->pid) {
      ChildExit e{it->name, it->pid, WIFEXITED(status) ? WEXITSTATUS(status) : -1,
                  WIFSIGNALED(status) ? WTERMSIG(status) : 0};
      out.push_back(e);
      it = running_.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

std::vector<ChildExit> Children::wait_all(std::chrono::milliseconds limit) {
  std::vector<ChildExit> out;
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!running_.empty() && std::chrono::steady_clock::now() < until) {
    for (auto& e : poll()) out.push_back(e);
    if (!running_.empty()) std::this_thread::sleep_for(std::chrono::milliseconds{10});
  }
  return out;
}

std::optional<ChildExit> Children::kill_one(const std::string& name) {
  for (auto it = running_.begin(); it != running_.end(); ++it) {
    if (it->name != name) continue;
    ::kill(it->pid, SIGKILL);
    int status = 0;
    ::waitpid(it->pid, &status, 0);
    ChildExit e{it->name, it->pid, -1, SIGKILL};
    running_.erase(it);
    return e;
  }
  return std::nullopt;
}

std::vector<ChildExit> Children::end_all(std::chrono::milliseconds grace) {
  for (const auto& c : running_) ::kill(c.pid, SIGTERM);
  std::vector<ChildExit> out = wait_all(grace);
  for (const auto& c : running_) ::kill(c.pid, SIGKILL);
  for (const auto& c : running_) {
    int status = 0;
    ::waitpid(c.pid, &status, 0);
    out.push_back(ChildExit{c.name, c.pid, -1, SIGKILL});
  }
  running_.clear();
  return out;
}

std::vector<pid_t> Children::pids() const {
  std::vector<pid_t> out;
  for (const auto& c : running_) out.push_back(c.pid);
  return out;
}

std::optional<std::string> run_to_completion(const std::string& name, const std::vector<std::string>& argv,
                                             std::chrono::milliseconds bound, const std::string& stderr_path) {
  Children child;
  if (auto error = child.spawn(name, argv, stderr_path)) return error;
  const std::vector<ChildExit> exits = child.wait_all(bound);
  if (exits.empty()) {
    child.end_all(std::chrono::milliseconds{2000});
    return name + " did not finish within " + std::to_string(bound.count() / 1000) + " s and was ended";
  }
  const ChildExit& e = exits.front();
  if (e.signal != 0 || e.code != 0) return e.describe();
  return std::nullopt;
}

std::string gnuplot_error_line(const std::string& text) {
  std::string named;
  std::string last;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    line = line.substr(first, line.find_last_not_of(" \t\r") + 1 - first);
    if (line.find_first_not_of("^ ") == std::string::npos) continue;  // the caret under the command
    if (line.find(" line ") != std::string::npos && line.find(':') != std::string::npos) named = line;
    last = line;
  }
  std::string out = named.empty() ? last : named;
  if (out.size() > 300) out = out.substr(0, 297) + "...";
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) c = '?';
  }
  return out;
}

std::optional<std::string> run_gnuplot(const std::string& script, const std::string& log,
                                       std::chrono::milliseconds bound) {
  auto failed = run_to_completion("gnuplot", {"gnuplot", script}, bound, log);
  if (failed) {
    auto text = io::read_input(log, std::uint64_t{1} << 20);
    const std::string line =
        std::holds_alternative<std::string>(text) ? gnuplot_error_line(std::get<std::string>(text)) : std::string();
    if (!line.empty()) *failed += ": " + line;
  }
  ::unlink(log.c_str());
  return failed;
}

std::string self_exe() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "row";
}

}  // namespace row::cli
