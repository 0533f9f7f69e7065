// Every tests/data/malformed_*.adam lists the diagnostics it must produce in its first
// lines, as "# expect: LINE:COL: message". Each must appear exactly, and nothing else.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "script/script_testing.h"

namespace adam::script {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> malformed_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(ADAM_SOURCE_DIR) / "tests" / "data"))
    if (e.path().filename().string().rfind("malformed_", 0) == 0 && e.path().extension() == ".adam")
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Malformed, EnoughCases) { EXPECT_GE(malformed_files().size(), 40u); }

TEST(Malformed, EachFileGivesExactlyItsExpectedErrors) {
  for (const auto& path : malformed_files()) {
    SCOPED_TRACE(path.filename().string());
    const std::string text = testing::read_file(path.string());
    std::vector<std::string> want;
    std::size_t pos = 0;
    const std::string tag = "# expect: ";
    while ((pos = text.find(tag, pos)) != std::string::npos) {
      const std::size_t end = text.find('\n', pos);
      want.push_back("f.adam:" + text.substr(pos + tag.size(), end - pos - tag.size()));
      pos = end;
    }
    ASSERT_FALSE(want.empty()) << "no '# expect:' lines";
    const auto result = load(text, "f.adam");
    ASSERT_FALSE(result.ok());
    std::vector<std::string> got;
    for (const auto& d : result.diagnostics()) {
      // the message format is file:line:col: error: ...
      const std::string s = d.format();
      const std::string bare = s.substr(0, s.find(": error: ")) + ": " + d.message;
      got.push_back(bare);
      EXPECT_GT(d.line, 0);
      EXPECT_GT(d.column, 0);
    }
    EXPECT_EQ(got, want);
  }
}

}  // namespace
}  // namespace adam::script
