// write_output (src/io/output_file.cpp): a new or regular file gets the text; a FIFO, a device or a directory in its
// place is refused in one line without blocking; nothing is left half-written when a refusal comes first.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "row/io/output_file.hpp"

namespace row::io {
namespace {

namespace fs = std::filesystem;

class WriteOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/row-output-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* name) const { return (dir_ / name).string(); }
  static std::string content(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(WriteOutput, CreatesANewFileAndTruncatesAnExistingOne) {
  EXPECT_FALSE(write_output(path("a.csv"), "first,longer\n"));
  EXPECT_EQ(content(path("a.csv")), "first,longer\n");
  EXPECT_FALSE(write_output(path("a.csv"), "x\n"));
  EXPECT_EQ(content(path("a.csv")), "x\n");
  EXPECT_FALSE(write_output(path("empty.csv"), ""));
  EXPECT_TRUE(fs::is_regular_file(path("empty.csv")));
}

TEST_F(WriteOutput, AFifoIsRefusedWithoutBlocking) {
  ASSERT_EQ(::mkfifo(path("fifo.csv").c_str(), 0600), 0);
  const auto problem = write_output(path("fifo.csv"), "text\n");
  ASSERT_TRUE(problem);
  EXPECT_EQ(*problem, "a FIFO, not a regular file");
}

TEST_F(WriteOutput, ADirectoryAndADeviceAreRefused) {
  fs::create_directory(path("dir.csv"));
  const auto dir = write_output(path("dir.csv"), "text\n");
  ASSERT_TRUE(dir);
  EXPECT_EQ(*dir, "a directory, not a regular file");
  const auto device = write_output("/dev/null", "text\n");
  ASSERT_TRUE(device);
  EXPECT_EQ(*device, "a character device, not a regular file");
}

TEST_F(WriteOutput, AMissingFolderIsTheSystemsReason) {
  const auto problem = write_output(path("no/such/dir/a.csv"), "text\n");
  ASSERT_TRUE(problem);
  EXPECT_EQ(*problem, "No such file or directory");
}

}  // namespace
}  // namespace row::io
