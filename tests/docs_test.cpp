// The documents the project keeps are true to the code: every document the code, the tests
// and the docs cite is in the repository, and the README's key tables list exactly the keys
// of the config field tables, with their defaults, ranges and units.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "core/numbers.h"
#include "evo/config.h"
#include "sim/settings.h"

namespace adam {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const fs::path kRoot = ADAM_SOURCE_DIR;

TEST(Docs, EveryCitedDocumentIsInTheRepository) {
  const std::regex cited(R"(([A-Za-z0-9_./-]*[A-Za-z0-9_-]+\.md)\b)");
  std::vector<fs::path> files = {kRoot / "README.md", kRoot / "CMakeLists.txt", kRoot / "Makefile"};
  for (const char* dir : {"src", "tests", "docs", "shaders", "templates", "examples", ".ci"})
    for (const auto& e : fs::recursive_directory_iterator(kRoot / dir))
      if (e.is_regular_file() && e.path().string().find("/tests/data/") == std::string::npos) files.push_back(e.path());
  int citations = 0;
  for (const auto& file : files) {
    const std::string text = read(file);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), cited); it != std::sregex_iterator(); ++it) {
      const std::string name = (*it)[1].str();
      ++citations;
      const bool found = fs::exists(kRoot / name) || fs::exists(file.parent_path() / name);
      EXPECT_TRUE(found) << fs::relative(file, kRoot).string() << " cites " << name << ", which is not in the repository";
    }
  }
  EXPECT_GT(citations, 10);
}

struct Row {
  std::string default_text, range, unit;
};

// the rows of the first key table after the heading or paragraph that mentions `marker`
std::map<std::string, Row> key_table(const std::string& readme, const std::string& marker) {
  std::map<std::string, Row> rows;
  const auto at = readme.find(marker);
  if (at == std::string::npos) return rows;
  const auto header = readme.find("| key | default | range | unit | meaning |", at);
  if (header == std::string::npos) return rows;
  std::istringstream in(readme.substr(header));
  std::string line;
  std::getline(in, line);  // header
  std::getline(in, line);  // rule
  while (std::getline(in, line) && line.rfind("| `", 0) == 0) {
    std::vector<std::string> cells;
    std::stringstream cellstream(line.substr(1));
    std::string cell;
    while (std::getline(cellstream, cell, '|')) {
      const auto b = cell.find_first_not_of(' ');
      const auto e = cell.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    if (cells.size() < 4) continue;
    const std::string key = cells[0].substr(1, cells[0].size() - 2);  // without the backquotes
    rows[key] = {cells[1], cells[2], cells[3]};
  }
  return rows;
}

TEST(Docs, TheReadmeListsEverySimulationSetting) {
  const auto rows = key_table(read(kRoot / "README.md"), "`[simulation]` section");
  const sim::Settings defaults;
  ASSERT_EQ(rows.size(), sim::setting_fields().size());
  for (const auto& f : sim::setting_fields()) {
    const auto row = rows.find(f.key);
    ASSERT_NE(row, rows.end()) << "the README's [simulation] table has no row for " << f.key;
    EXPECT_EQ(row->second.default_text, core::format_double(sim::get(defaults, f))) << f.key;
    EXPECT_EQ(row->second.range, "[" + core::format_double(f.min) + ", " + core::format_double(f.max) + "]") << f.key;
    EXPECT_EQ(row->second.unit, f.unit) << f.key;
  }
}

TEST(Docs, TheReadmeListsEveryEvolutionKey) {
  const auto rows = key_table(read(kRoot / "README.md"), "The `[evolution]` section");
  const evo::Config defaults;
  ASSERT_EQ(rows.size(), evo::config_fields().size());
  for (const auto& f : evo::config_fields()) {
    const auto row = rows.find(f.key);
    ASSERT_NE(row, rows.end()) << "the README's [evolution] table has no row for " << f.key;
    EXPECT_EQ(row->second.default_text, evo::format_value(f, evo::get(defaults, f))) << f.key;
    const std::string lo = f.min_field ? std::string(f.min_field) : evo::format_value(f, f.min);
    const std::string hi = f.max_field ? std::string(f.max_field) : evo::format_value(f, f.max);
    EXPECT_EQ(row->second.range, (f.open_min ? "(" : "[") + lo + ", " + hi + "]") << f.key;
    EXPECT_EQ(row->second.unit, f.unit) << f.key;
  }
}

}  // namespace
}  // namespace adam
