#include "children.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <thread>

extern char** environ;

namespace row::cli {

std::string ChildExit::describe() const {
  if (signal != 0) return name + " (pid " + std::to_string(pid) + ") was killed by signal " + strsignal(signal);
  return name + " (pid " + std::to_string(pid) + ") exited with code " + std::to_string(code);
}

Children::~Children() { end_all(std::chrono::milliseconds{2000}); }

std::optional<std::string> Children::spawn(const std::string& name, const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ);
  if (rc != 0) return "cannot start " + name + ": " + std::strerror(rc);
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
                                             std::chrono::milliseconds bound) {
  Children child;
  if (auto error = child.spawn(name, argv)) return error;
  const std::vector<ChildExit> exits = child.wait_all(bound);
  if (exits.empty()) {
    child.end_all(std::chrono::milliseconds{2000});
    return name + " did not finish within " + std::to_string(bound.count() / 1000) + " s and was ended";
  }
  const ChildExit& e = exits.front();
  if (e.signal != 0 || e.code != 0) return e.describe();
  return std::nullopt;
}

std::string self_exe() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "row";
}

}  // namespace row::cli
