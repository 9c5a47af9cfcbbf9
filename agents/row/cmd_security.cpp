// row security init DIR --vehicles car1,car2,...: the files a secure fleet needs (DDS Security, docs/security.md;
// what they are: row/security/key_material.hpp), made with the openssl command, which this file runs. Nothing here is
// ever committed: the command writes them where it is told, through a staging directory, all or nothing.
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "children.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "plan_options.hpp"
#include "row/protocol/messages.hpp"
#include "row/protocol/validation.hpp"
#include "row/scenario/scenario.hpp"
#include "row/security/key_material.hpp"

extern char** environ;

namespace row::cli {
namespace {

namespace fs = std::filesystem;

/// Runs `openssl args...`, its output into `log`. @return an error message, or empty on success.
std::string openssl(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> all{"openssl"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  close_inherited(actions);
  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, "openssl", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return "cannot run openssl (is it installed?)";
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  std::ostringstream why;
  why << "openssl " << args.front() << " failed; its output:\n" << std::ifstream(log).rdbuf();
  return why.str();
}

/// @return a reason when `id` is not a vehicle id (the transport's rule), or nullopt.
std::optional<std::string> id_problem(const std::string& id, const char* what) {
  if (valid_vehicle_id(id)) return std::nullopt;
  const std::string shown = id.size() <= 40 ? id : id.substr(0, 40) + "...";
  return std::string(what) + " '" + shown + "' is not a vehicle id (1..31 of [A-Za-z0-9_-])";
}

/// @return the ids of a comma-separated list, or an error message in `why`: an id that is not a vehicle id, or one
///         named twice.
std::vector<std::string> split_ids(const std::string& list, std::string& why) {
  std::vector<std::string> ids;
  std::stringstream in(list);
  std::string id;
  while (std::getline(in, id, ',')) {
    if (id.empty()) continue;
    if (auto bad = id_problem(id, "--vehicles:")) {
      why = *bad;
      return {};
    }
    ids.push_back(id);
  }
  if (ids.empty()) why = "--vehicles names no vehicle";
  return ids;
}

/// @return the ids of every vehicle of scenario `path`, generated traffic included, or an error message in `why`.
std::vector<std::string> scenario_ids(const std::string& path, std::string& why) {
  const auto loaded = scenario::load(path);
  if (const auto* problems = std::get_if<std::vector<scenario::Problem>>(&loaded)) {
    why = "--scenario: " + to_string(problems->front());
    return {};
  }
  std::vector<std::string> ids;
  for (const auto& v : std::get<scenario::Plan>(loaded).vehicles) ids.push_back(v.setup.id);
  return ids;
}

/// Adds the fleet's identity to `ids`. @return why the identities cannot be made: the fleet id is not a vehicle id,
/// or an id is named twice (the fleet id among the vehicles included); nullopt when they can.
std::optional<std::string> add_fleet_id(std::vector<std::string>& ids, const std::string& fleet_id) {
  if (!fleet_id.empty()) {
    if (auto bad = id_problem(fleet_id, "--fleet-id")) return bad;
    ids.push_back(fleet_id);
  }
  std::set<std::string> seen;
  for (const auto& id : ids) {
    if (!seen.insert(id).second) {
      return "'" + id + "' is named twice" + (id == fleet_id ? std::string(" (it is also --fleet-id)") : "");
    }
  }
  return std::nullopt;
}

/// The directory a run writes into: a hidden sibling of DIR, renamed to DIR when every file is made, removed (with
/// the parents this run created) on every other path, so that no half-made set is ever left.
class Staging {
 public:
  /// @return why DIR cannot be made: it exists and is not an empty directory, or the sibling cannot be created.
  std::optional<std::string> open(fs::path dir) {
    if (!dir.has_filename()) dir = dir.parent_path();  // "keys/" is "keys"
    dir_ = dir;
    std::error_code ec;
    const auto status = fs::symlink_status(dir, ec);
    if (fs::exists(status)) {
      if (!fs::is_directory(status) || !fs::is_empty(dir, ec)) {
        return dir.string() + (fs::exists(dir / "ca_key.pem") ? " already holds a CA; use a new directory"
                                                              : " exists and is not an empty directory");
      }
    }
    const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) created_ = p;
    fs::create_directories(parent, ec);
    if (ec) return "cannot create " + parent.string() + ": " + ec.message();
    std::string name = (parent / ("." + dir.filename().string() + ".partial-XXXXXX")).string();
    if (::mkdtemp(name.data()) == nullptr) return "cannot create a directory in " + parent.string();
    staging_ = name;
    return std::nullopt;
  }
  const fs::path& path() const noexcept { return staging_; }
  /// Renames the staging directory to DIR. @return an error message, or empty.
  std::string commit() {
    std::error_code ec;
    fs::rename(staging_, dir_, ec);
    if (ec) return "cannot rename " + staging_.string() + " to " + dir_.string() + ": " + ec.message();
    staging_.clear();
    created_.clear();
    return {};
  }
  ~Staging() {
    std::error_code ec;
    if (!staging_.empty()) fs::remove_all(staging_, ec);
    if (!created_.empty()) fs::remove_all(created_, ec);
  }
  Staging() = default;
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;

 private:
  fs::path dir_, staging_;
  fs::path created_;  ///< the outermost parent this run created; empty: none
};

}  // namespace

void add_security(CLI::App& app, Context& context) {
  struct Options {
    std::string dir;
    std::string vehicles;
    std::string scenario;
    std::string fleet_id = "fleet";
  };
  auto o = std::make_shared<Options>();
  CLI::App* security = app.add_subcommand("security", "DDS Security for a fleet (docs/security.md)");
  security->require_subcommand(1);
  CLI::App* cmd = security->add_subcommand(
      "init", "Make a CA, a certificate, key and permissions per vehicle, and the governance, with openssl");
  cmd->add_option("dir", o->dir, "where to write them (created; must not exist or be an empty directory)")->required();
  auto* vehicles = cmd->add_option("--vehicles", o->vehicles, "the vehicle ids, comma-separated (e.g. car1,car2)");
  auto* scenario = cmd->add_option("--scenario", o->scenario,
                                   "a scenario file: an identity for each of its vehicles, generated traffic included "
                                   "(the built-in one: `row scenario default > FILE`)");
  vehicles->excludes(scenario);
  cmd->add_option("--fleet-id", o->fleet_id, "the identity of `row fleet`'s own participant; empty: none")
      ->capture_default_str();
  cmd->footer(
      "Then: row fleet --secure DIR ... (every vehicle of the scenario needs an identity in DIR). "
      "Exit codes: 0 done, 2 bad arguments or openssl failed (nothing is left behind).");
  cmd->callback([o, &context] {
    context.exit_code = to_int(ExitCode::usage);
    std::string why;
    if (o->vehicles.empty() && o->scenario.empty()) why = "--vehicles or --scenario is needed";
    auto ids = why.empty() ? (o->scenario.empty() ? split_ids(o->vehicles, why) : scenario_ids(o->scenario, why))
                           : std::vector<std::string>{};
    if (why.empty()) why = add_fleet_id(ids, o->fleet_id).value_or("");
    Staging staging;
    if (why.empty()) why = staging.open(o->dir).value_or("");
    if (why.empty()) why = security::make_key_material(staging.path(), ids, std::chrono::system_clock::now(), openssl);
    if (why.empty()) why = staging.commit();
    if (!why.empty()) {
      std::cerr << "row security init: " << why << '\n';
      return;
    }
    std::printf("row security init: CA, governance and %zu identities in %s\n", ids.size(), o->dir.c_str());
    context.exit_code = to_int(ExitCode::ok);
  });
}

}  // namespace row::cli
