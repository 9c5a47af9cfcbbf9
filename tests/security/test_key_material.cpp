// row::security's key material (row/security/key_material.hpp) without openssl: the documents, and the commands a
// recording runner is handed, in order; a failing command stops the rest.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "row/security/key_material.hpp"

namespace row::security {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string name = (fs::temp_directory_path() / "row-key-material-XXXXXX").string();
    path = ::mkdtemp(name.data());
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// 2026-01-01T00:00:00Z
const auto new_year = std::chrono::system_clock::time_point(std::chrono::seconds{1767225600});

TEST(KeyMaterial, PermissionsBindAnIdToItsPartitionAndAreDatedFromNow) {
  const std::string x = permissions_xml("car1", new_year);
  EXPECT_NE(x.find("<subject_name>CN=car1,O=row,C=NL</subject_name>"), std::string::npos);
  EXPECT_NE(x.find("<partition>car1</partition><partition>s*.car1</partition>"), std::string::npos);
  EXPECT_NE(x.find("<not_before>2025-12-31T00:00:00</not_before>"), std::string::npos);  // a day before now
  EXPECT_NE(x.find("<topic>row_merge_request</topic>"), std::string::npos);
  EXPECT_NE(x.find("<default>DENY</default>"), std::string::npos);
  EXPECT_NE(x.find("<max>230</max>"), std::string::npos);
}

TEST(KeyMaterial, TheGovernanceAdmitsOnlyAuthenticatedParticipants) {
  const std::string x = governance_xml();
  EXPECT_NE(x.find("<allow_unauthenticated_participants>false</allow_unauthenticated_participants>"),
            std::string::npos);
  EXPECT_NE(x.find("<data_protection_kind>ENCRYPT</data_protection_kind>"), std::string::npos);
}

TEST(KeyMaterial, TheCommandsComeInOrderAndTheDocumentsAreWritten) {
  ScratchDir dir;
  std::vector<std::string> commands;
  const auto runner = [&](const std::vector<std::string>& args, const fs::path&) {
    commands.push_back(args.front());
    return std::string();
  };
  EXPECT_EQ(make_key_material(dir.path, {"car1", "fleet"}, new_year, runner), "");
  const std::vector<std::string> expected{"genpkey", "req", "smime",            // the CA, governance
                                          "genpkey", "req", "x509",  "smime",   // car1
                                          "genpkey", "req", "x509",  "smime"};  // fleet
  EXPECT_EQ(commands, expected);
  EXPECT_EQ(text_of(dir.path / "governance.xml"), governance_xml());
  EXPECT_EQ(text_of(dir.path / "car1" / "permissions.xml"), permissions_xml("car1", new_year));
  EXPECT_TRUE(fs::exists(dir.path / "fleet" / "permissions.xml"));
}

TEST(KeyMaterial, AFailingCommandStopsTheRestWithItsMessage) {
  ScratchDir dir;
  int runs = 0;
  const auto runner = [&](const std::vector<std::string>& args, const fs::path&) {
    ++runs;
    return args.front() == "req" ? std::string("openssl req failed") : std::string();
  };
  EXPECT_EQ(make_key_material(dir.path, {"car1"}, new_year, runner), "openssl req failed");
  EXPECT_EQ(runs, 2);  // genpkey, then the failing req; nothing after it
  EXPECT_FALSE(fs::exists(dir.path / "car1"));
}

}  // namespace
}  // namespace row::security
