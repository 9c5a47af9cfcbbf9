// row conform: the protocol conformance kit. Plays the counterpart of an implementation under test (IUT) over DDS,
// case by case, each on a scene the IUT is started on (docs/conformance.md).
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "children.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "row/conform/cases.hpp"
#include "row/conform/junit.hpp"
#include "row/conform/scene.hpp"
#include "row/io/output_file.hpp"
#include "signals.hpp"

namespace row::cli {
namespace {

using namespace std::chrono;

struct ConformOptions {
  std::string role;
  std::string peer;
  std::string vendor = "cyclonedds";
  std::string iut_vendor;
  int domain = 0;
  std::string cases;
  std::string junit;
  std::string iut;
  std::string vendor_config;
  std::string scene;
  int startup_ms = 1500;
  std::string start = "epoch";
  double startup_bound_s = 60.0;
  bool list = false;
};

/// Splits a command template into words: blanks separate, '...' and "..." group.
std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (const char c : text) {
    if (quote) {
      if (c == quote)
        quote = 0;
      else
        word += c;
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == ' ' || c == '\t') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

/// @return `name` found on PATH when it has no slash (posix_spawn does not search).
std::string on_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string candidate = dirs.substr(start, end - start) + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return name;
}

/// One case: its scene written, the kit's transport opened, the IUT started, the case played, the IUT ended.
conform::Verdict run_one(const conform::CaseInfo& info, const ConformOptions& o, const std::filesystem::path& dir) {
  conform::SceneOptions scene_options;
  scene_options.vendor = o.iut_vendor.empty() ? o.vendor : o.iut_vendor;
  scene_options.domain_id = o.domain;
  const std::string text = *conform::scene_text(info.scene, o.peer, scene_options);
  const std::filesystem::path file = dir / (info.name + ".textproto");
  std::ofstream(file) << text;
  auto parsed = scenario::parse(text, file.string());
  if (auto* problems = std::get_if<std::vector<scenario::Problem>>(&parsed)) {
    return conform::fail("scene", "", "a valid scene", scenario::to_string(problems->front()));
  }
  const auto& plan = std::get<scenario::Plan>(parsed);

  transport::BackendConfig config;
  config.domain_id = o.domain;
  config.participant_name = "row-conform";
  config.vendor_config_file = o.vendor_config;
  auto opened = transport::Transport::open(o.vendor, config);
  if (auto* e = std::get_if<transport::Error>(&opened))
    return conform::fail("transport", "", "a transport", e->message);
  auto& t = *std::get<std::unique_ptr<transport::Transport>>(opened);

  // Run time 0: a fixed instant handed to the IUT (epoch), or the instant the kit writes tick 0 after the join.
  const bool join = o.start == "join";
  auto epoch = std::make_shared<system_clock::time_point>(system_clock::now() + milliseconds{join ? 0 : o.startup_ms});
  const auto epoch_ns = duration_cast<nanoseconds>(epoch->time_since_epoch()).count();
  std::vector<std::string> argv = split_words(o.iut);
  for (auto& a : argv) {
    replace_all(a, "{scene}", file.string());
    replace_all(a, "{epoch_ns}", std::to_string(epoch_ns));
    replace_all(a, "{peer}", o.peer);
    replace_all(a, "{domain}", std::to_string(o.domain));
  }
  argv.front() = on_path(argv.front());
  Children iut;
  if (auto error = iut.spawn(o.peer, argv)) return conform::fail("IUT", "", "the IUT started", *error);

  conform::KitClock clock;
  clock.now = [epoch] { return duration_cast<Time>(system_clock::now() - *epoch); };
  clock.sleep_until = [epoch](Time at) {
    std::this_thread::sleep_until(*epoch + duration_cast<system_clock::duration>(at));
  };
  const auto started = steady_clock::now();
  conform::Counterpart kit(plan, o.peer, t, clock);
  const auto bound = duration_cast<Duration>(duration<double>{o.startup_bound_s});
  conform::Verdict v =
      join && !kit.join(bound, [epoch] { *epoch = system_clock::now(); })
          ? conform::fail("join", "StepReport",
                          "the IUT ready (StepReport step 0) within " + conform::seconds_text(bound), "no ready report")
          : conform::run_case(info, kit);
  v.took = duration_cast<Duration>(steady_clock::now() - started);
  for (const auto& exit : iut.poll()) {
    if (exit.code != 0) v.note += (v.note.empty() ? "" : "; ") + std::string("the IUT ") + exit.describe();
  }
  iut.end_all(milliseconds{2000});
  return v;
}

int run(const ConformOptions& o, const std::atomic<bool>& stop) {
  if (o.list) {
    for (const auto& c : conform::catalogue()) {
      if (conform::matches(o.cases, c.name)) std::cout << c.name << "  [" << c.scene << "]  " << c.description << '\n';
    }
    return to_int(ExitCode::ok);
  }
  if (!o.scene.empty()) {
    const auto text = conform::scene_text(o.scene, o.peer.empty() ? "iut" : o.peer,
                                          {o.iut_vendor.empty() ? o.vendor : o.iut_vendor, o.domain});
    if (!text) {
      std::cerr << "row conform: no scene '" << o.scene << "' (scenes: responder, merging, merging-rival)\n";
      return to_int(ExitCode::usage);
    }
    std::cout << *text;
    return to_int(ExitCode::ok);
  }
  if (o.start == "join" && o.iut.find("{epoch_ns}") != std::string::npos) {
    std::cerr << "row conform: --start join gives the IUT no epoch: --iut must not contain {epoch_ns}\n";
    return to_int(ExitCode::usage);
  }
  if (o.role.empty() || o.peer.empty() || o.iut.empty()) {
    std::cerr << "row conform: --role, --peer and --iut are needed to run cases (--list, --scene need none)\n";
    return to_int(ExitCode::usage);
  }
  for (const std::string_view taken :
       {conform::kit_ego, conform::kit_f2, conform::kit_l2, conform::kit_other, conform::kit_rival}) {
    if (o.peer == taken) {
      std::cerr << "row conform: --peer must not be one of the kit's ids (ego, f2, l2, f9, vb)\n";
      return to_int(ExitCode::usage);
    }
  }
  std::vector<const conform::CaseInfo*> selected;
  for (const auto& c : conform::catalogue()) {
    if (to_string(c.role) == o.role && conform::matches(o.cases, c.name)) selected.push_back(&c);
  }
  if (selected.empty()) {
    std::cerr << "row conform: no " << o.role << " case matches '" << o.cases << "' (row conform --list)\n";
    return to_int(ExitCode::usage);
  }
  char dir_template[] = "/tmp/row-conform-XXXXXX";
  if (!::mkdtemp(dir_template)) {
    std::cerr << "row conform: cannot make a folder for the scenes\n";
    return to_int(ExitCode::usage);
  }
  const std::filesystem::path dir(dir_template);
  std::vector<conform::Verdict> verdicts;
  std::vector<std::string> roles;
  for (const auto* c : selected) {
    if (stop.load()) break;
    verdicts.push_back(run_one(*c, o, dir));
    roles.push_back(o.role);
    std::cout << verdicts.back().line() << std::endl;
  }
  std::filesystem::remove_all(dir);
  std::size_t passed = 0;
  for (const auto& v : verdicts) {
    if (v.passed()) ++passed;
  }
  std::cout << passed << " of " << selected.size() << " cases passed\n";
  if (!o.junit.empty()) {
    std::ostringstream out;
    conform::write_junit(out,
                         "row conform --role " + o.role + " --peer " + o.peer + " (kit " + o.vendor + ", IUT " +
                             (o.iut_vendor.empty() ? o.vendor : o.iut_vendor) + ")",
                         verdicts, roles);
    if (const auto problem = io::write_output(o.junit, out.str())) {  // a FIFO or a device is refused
      std::cerr << "row conform: cannot write " << o.junit << ": " << *problem << '\n';
      return to_int(ExitCode::usage);
    }
  }
  if (stop.load()) return to_int(ExitCode::interrupted);
  return to_int(passed == selected.size() ? ExitCode::ok : ExitCode::failed);
}

}  // namespace

void add_conform(CLI::App& app, Context& context) {
  auto o = std::make_shared<ConformOptions>();
  CLI::App* cmd = app.add_subcommand("conform",
                                     "Protocol conformance kit: test an implementation of the negotiation "
                                     "protocol over DDS (docs/conformance.md)");
  cmd->add_option("--role", o->role, "the role of the implementation under test")
      ->check(CLI::IsMember({"merging", "responder"}));
  cmd->add_option("--peer", o->peer, "the vehicle id of the implementation under test");
  cmd->add_option("--vendor", o->vendor, "the kit's DDS vendor")->capture_default_str();
  cmd->add_option("--iut-vendor", o->iut_vendor, "the vendor written into the scenes for the IUT (default: --vendor)");
  cmd->add_option("--domain", o->domain, "DDS domain id of the kit and the scenes")
      ->capture_default_str()
      ->transform(integer_in(0, 232));
  cmd->add_option("--cases", o->cases, "a glob or regex on case names (default: every case of the role)")
      ->check([](const std::string& p) { return conform::valid_pattern(p) ? std::string() : "not a valid pattern"; });
  cmd->add_option("--junit", o->junit, "write a JUnit XML report to this file");
  cmd->add_option("--iut", o->iut,
                  "the command that starts the IUT for one case, with {scene}, {epoch_ns}, {peer}, "
                  "{domain}; e.g. \"row vehicle --scenario {scene} --id {peer} --epoch-ns {epoch_ns}\"");
  cmd->add_option("--vendor-config", o->vendor_config, "a vendor XML file for the kit (default: loopback only)");
  cmd->add_option("--startup-ms", o->startup_ms, "run time 0 of each case is this long after the IUT is started")
      ->capture_default_str()
      ->transform(integer_in(0, 3600000));
  cmd->add_option("--start", o->start,
                  "epoch: the IUT is given run time 0 ({epoch_ns}, --startup-ms ahead); join: "
                  "the IUT joins as `row vehicle --join` does, and run time 0 is tick 0")
      ->capture_default_str()
      ->check(CLI::IsMember({"epoch", "join"}));
  cmd->add_option("--startup-bound", o->startup_bound_s, "--start join: seconds the IUT has to report ready")
      ->capture_default_str()
      ->check(duration_s());
  cmd->add_option("--scene", o->scene, "print the scene (responder, merging, merging-rival) with --peer and exit");
  cmd->add_flag("--list", o->list, "print the catalogue, one line per case, and exit");
  cmd->footer(
      "Exit codes: 0 every selected case passed, 1 a case failed or was inconclusive, 2 usage or set-up "
      "error, 4 interrupted.");
  cmd->callback([o, &context] { context.exit_code = run(*o, install_stop_handlers()); });
}

}  // namespace row::cli
