// The smoke test of `row bench` (label bench): a short latency run on one vendor, its JSON object checked field by
// field, and no child process left behind. Not a measurement: the figures live in docs/performance.md.
//   test_bench_smoke --row=PATH --vendor=cyclonedds --domain=176
#include <gtest/gtest.h>

#include <dirent.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

std::string row_exe = "row";
std::string vendor = "cyclonedds";
int domain = 176;

/// @return what `command` printed on stdout (its exit status in `status`).
std::string run(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe) != nullptr) out += buf.data();
  status = ::pclose(pipe);
  return out;
}

/// @return how many processes run `row bench peer` on `domain_id` (or the next one, the raw pair's).
int peers_running(int domain_id) {
  int n = 0;
  DIR* proc = ::opendir("/proc");
  if (proc == nullptr) return -1;
  while (const dirent* e = ::readdir(proc)) {
    std::ifstream in(std::string("/proc/") + e->d_name + "/cmdline");
    std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (char& c : cmdline) c = c == '\0' ? ' ' : c;
    const bool peer = cmdline.find(" bench peer ") != std::string::npos;
    const bool ours = cmdline.find("--domain=" + std::to_string(domain_id) + " ") != std::string::npos ||
                      cmdline.find("--domain=" + std::to_string(domain_id + 1) + " ") != std::string::npos;
    if (peer && ours) ++n;
  }
  ::closedir(proc);
  return n;
}

TEST(BenchSmoke, LatencyPrintsEveryFieldAndLeavesNoProcess) {
  int status = -1;
  const std::string out = run(row_exe + " bench latency --vendor " + vendor + " --samples 20 --background 2 --json" +
                                  " --limit 20 --domain " + std::to_string(domain),
                              status);
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out, nullptr, false);
  ASSERT_TRUE(j.is_object()) << out;
  for (const char* field : {"vendor", "samples", "raw_p50_us", "raw_p99_us", "negotiation_p50_us", "negotiation_p90_us",
                            "negotiation_p99_us", "negotiation_max_us", "ratio_p50", "ratio_p99"}) {
    EXPECT_TRUE(j.contains(field)) << field << " missing in " << out;
  }
  EXPECT_EQ(j.value("vendor", ""), vendor);
  EXPECT_EQ(j.value("samples", 0), 20);
  const double raw50 = j.value("raw_p50_us", 0.0), raw99 = j.value("raw_p99_us", 0.0);
  const double n50 = j.value("negotiation_p50_us", 0.0), n90 = j.value("negotiation_p90_us", 0.0);
  const double n99 = j.value("negotiation_p99_us", 0.0), nmax = j.value("negotiation_max_us", 0.0);
  EXPECT_GT(raw50, 0.0);
  EXPECT_LE(raw50, raw99);
  EXPECT_GT(n50, 0.0);
  EXPECT_LE(n50, n90);
  EXPECT_LE(n90, n99);
  EXPECT_LE(n99, nmax);
  // Every round trip of both kinds took less than the 3 s feedback window, or it would not be a sample.
  EXPECT_LT(nmax, 3e6);
  EXPECT_NEAR(j.value("ratio_p50", 0.0), n50 / raw50, 1e-6 * n50 / raw50);
  EXPECT_NEAR(j.value("ratio_p99", 0.0), n99 / raw99, 1e-6 * n99 / raw99);
  EXPECT_EQ(peers_running(domain), 0);
}

/// Runs `command` and parses its whole stdout as JSON: one object and nothing else (human lines go to stderr).
nlohmann::json only_json_on_stdout(const std::string& command) {
  int status = -1;
  const std::string out = run(command + " 2>/dev/null", status);
  EXPECT_EQ(status, 0) << command << "\n" << out;
  const nlohmann::json j = nlohmann::json::parse(out, nullptr, false);  // strict: text before or after fails
  EXPECT_TRUE(j.is_object()) << command << ": stdout is not one JSON object:\n" << out;
  return j;
}

TEST(BenchSmoke, LockstepJsonIsAllOfStdout) {
  const auto j = only_json_on_stdout(row_exe + " bench lockstep --vendor " + vendor + " --vehicles 3 --until 2" +
                                     " --json --domain " + std::to_string(domain + 2));
  EXPECT_TRUE(j.contains("speedup")) << j.dump();
  EXPECT_EQ(j.value("vehicles", 0), 3) << j.dump();
}

TEST(BenchSmoke, ScaleJsonIsAllOfStdout) {
  const auto j = only_json_on_stdout(row_exe + " bench scale --vendor " + vendor + " --vehicles 3 --window 1" +
                                     " --discovery-bound 20 --json --domain " + std::to_string(domain + 3));
  EXPECT_EQ(j.value("vehicles", 0), 3) << j.dump();
  EXPECT_TRUE(j.contains("cpu_percent_host")) << j.dump();
}

TEST(BenchSmoke, AreasJsonIsAllOfStdout) {
  const auto j = only_json_on_stdout(row_exe + " areas --v-ego 20 --v-l1 20 --v-l2 20 --v-f2 20");
  EXPECT_TRUE(j.contains("forbidden_f2")) << j.dump();
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--row=", 0) == 0) row_exe = a.substr(6);
    if (a.rfind("--vendor=", 0) == 0) vendor = a.substr(9);
    if (a.rfind("--domain=", 0) == 0) domain = std::stoi(a.substr(9));
  }
  return RUN_ALL_TESTS();
}
