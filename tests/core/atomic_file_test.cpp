#include "core/atomic_file.h"
#include "support/files.h"

#include <gtest/gtest.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace adam::core {
namespace {

using testing::read_file;

class AtomicFile : public ::testing::Test {
 protected:
  testing::TempDir tmp;
  const std::string& dir = tmp.path();
};

TEST_F(AtomicFile, WritesAndReplaces) {
  const std::string path = dir + "/a.txt";
  EXPECT_TRUE(write_file_atomic(path, "one").ok());
  EXPECT_EQ(read_file(path), "one");
  EXPECT_TRUE(write_file_atomic(path, "two").ok());
  EXPECT_EQ(read_file(path), "two");
  // no temp file left behind
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(AtomicTempName, OnlyNamesThatWriteFileAtomicLeaves) {
  EXPECT_TRUE(is_atomic_temp_name("log.csv.tmp.1234"));
  EXPECT_TRUE(is_atomic_temp_name(".hidden.tmp.7"));
  EXPECT_FALSE(is_atomic_temp_name("notes.tmp.txt"));
  EXPECT_FALSE(is_atomic_temp_name("log.csv.tmp."));
  EXPECT_FALSE(is_atomic_temp_name(".tmp.12"));
  EXPECT_FALSE(is_atomic_temp_name("log.csv"));
}

TEST_F(AtomicFile, FailedRenameLeavesTargetAndNoTempFile) {
  // a non-empty directory cannot be replaced by a file, even by root
  const std::string path = dir + "/target";
  std::filesystem::create_directory(path);
  std::ofstream(path + "/keep") << "x";
  const std::string err = format_all(write_file_atomic(path, "new").diagnostics());
  EXPECT_NE(err.find(path), std::string::npos) << err;
  EXPECT_TRUE(std::filesystem::is_directory(path));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST_F(AtomicFile, ParentThatIsAFileIsAnError) {
  std::ofstream(dir + "/file") << "x";
  const std::string err = format_all(write_file_atomic(dir + "/file/a.txt", "x").diagnostics());
  EXPECT_NE(err.find("cannot write '" + dir + "/file/a.txt'"), std::string::npos) << err;
}

TEST_F(AtomicFile, MissingDirectoryIsAnError) {
  const std::string err = format_all(write_file_atomic(dir + "/no/such/a.txt", "x").diagnostics());
  EXPECT_NE(err.find("cannot write '" + dir + "/no/such/a.txt'"), std::string::npos) << err;
}

}  // namespace
}  // namespace adam::core
