// The subsystems of src/ depend on each other in one direction only (DESIGN.md):
// an #include of "other/..." from src/<sub> must be an edge of this table.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace {

namespace fs = std::filesystem;

// what each subsystem may include (the closure of DESIGN.md's arrows)
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"core", {}},
    {"robot", {"core"}},
    {"script", {"robot", "core"}},
    {"sim", {"robot", "core"}},
    {"evo", {"sim", "robot", "core"}},
    {"render", {"core"}},
    {"video", {"core"}},
    {"report", {"evo", "sim", "robot", "core"}},
    {"interop", {"sim", "robot", "core"}},
    {"app", {"core", "robot", "script", "sim", "evo", "render", "video", "report", "interop"}},
};

// "sim" for a line `#include "sim/episode.h"`, else empty
std::string included_subsystem(const std::string& line) {
  const auto hash = line.find_first_not_of(" \t");
  if (hash == std::string::npos || line.compare(hash, 8, "#include") != 0) return {};
  const auto open = line.find('"', hash);
  if (open == std::string::npos) return {};
  const auto slash = line.find('/', open);
  const auto close = line.find('"', open + 1);
  if (slash == std::string::npos || slash > close) return {};
  return line.substr(open + 1, slash - open - 1);
}

TEST(Layering, IncludesFollowTheDependencyDirection) {
  const fs::path src = fs::path(ADAM_SOURCE_DIR) / "src";
  int checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    if (!e.is_regular_file()) continue;
    const auto ext = e.path().extension();
    if (ext != ".h" && ext != ".cpp") continue;
    const std::string sub = fs::relative(e.path(), src).begin()->string();
    const auto allowed = kAllowed.find(sub);
    ASSERT_NE(allowed, kAllowed.end()) << "src/" << sub << " is not a subsystem of DESIGN.md";
    std::ifstream in(e.path());
    std::string line;
    int lineno = 0;
    while (std::getline(in, line)) {
      ++lineno;
      const std::string target = included_subsystem(line);
      if (target.empty()) continue;
      ++checked;
      if (target == sub) continue;
      EXPECT_TRUE(allowed->second.count(target))
          << fs::relative(e.path(), src).string() << ":" << lineno << " includes " << target << "/ but " << sub
          << " may not depend on " << target;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(Layering, TheTableHasNoCycles) {
  for (const auto& [sub, deps] : kAllowed)
    for (const auto& d : deps) EXPECT_FALSE(kAllowed.at(d).count(sub)) << sub << " <-> " << d;
}

// third-party libraries stay in the one subsystem that owns them
TEST(Layering, LibrariesStayInTheirSubsystem) {
  const std::map<std::string, std::string> owner = {{"ode/", "sim"}, {"GL/", "render"}, {"opencv2/", "video"},
                                                    {"png.h", "video"}};
  const fs::path src = fs::path(ADAM_SOURCE_DIR) / "src";
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    if (!e.is_regular_file()) continue;
    const std::string sub = fs::relative(e.path(), src).begin()->string();
    std::ifstream in(e.path());
    std::string line;
    while (std::getline(in, line)) {
      if (line.find("#include <") == std::string::npos) continue;
      for (const auto& [lib, who] : owner)
        EXPECT_FALSE(line.find("<" + lib) != std::string::npos && sub != who)
            << fs::relative(e.path(), src).string() << " includes " << lib << " which belongs to " << who;
    }
  }
}

}  // namespace
