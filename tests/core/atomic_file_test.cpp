#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace adam::core {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/adam_atomic_XXXXXX";
    dir = mkdtemp(tmpl);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string dir;
};

TEST_F(AtomicFile, WritesAndReplaces) {
  const std::string path = dir + "/a.txt";
  EXPECT_EQ(write_file_atomic(path, "one"), "");
  EXPECT_EQ(slurp(path), "one");
  EXPECT_EQ(write_file_atomic(path, "two"), "");
  EXPECT_EQ(slurp(path), "two");
  // no temp file left behind
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST_F(AtomicFile, FailedRenameLeavesTargetAndNoTempFile) {
  // a non-empty directory cannot be replaced by a file, even by root
  const std::string path = dir + "/target";
  std::filesystem::create_directory(path);
  std::ofstream(path + "/keep") << "x";
  const std::string err = write_file_atomic(path, "new");
  EXPECT_NE(err.find(path), std::string::npos) << err;
  EXPECT_TRUE(std::filesystem::is_directory(path));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST_F(AtomicFile, ParentThatIsAFileIsAnError) {
  std::ofstream(dir + "/file") << "x";
  const std::string err = write_file_atomic(dir + "/file/a.txt", "x");
  EXPECT_NE(err.find("cannot create"), std::string::npos) << err;
}

TEST_F(AtomicFile, MissingDirectoryIsAnError) {
  const std::string err = write_file_atomic(dir + "/no/such/a.txt", "x");
  EXPECT_NE(err.find("cannot create"), std::string::npos) << err;
}

}  // namespace
}  // namespace adam::core
