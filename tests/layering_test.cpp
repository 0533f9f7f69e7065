// The subsystems of src/ depend on each other in one direction only (docs/architecture.md):
// an #include of "other/..." from src/<sub> must be an edge of this table, every edge of
// the table is used, and each third-party library is included by the one subsystem that
// owns it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace {

namespace fs = std::filesystem;

// what each subsystem includes directly, and nothing more
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"core", {}},
    {"stats", {"core"}},
    {"robot", {"core"}},
    {"script", {"robot", "core"}},
    {"sim", {"robot", "core"}},
    {"evo", {"robot", "core"}},
    {"farm", {"evo", "robot", "core"}},
    {"render", {"core"}},
    {"video", {"core"}},
    {"media", {"render", "video", "sim", "robot", "core"}},
    {"runs", {"script", "sim", "evo", "farm", "robot", "core"}},
    {"interop", {"sim", "robot", "core"}},
    {"report", {"runs", "media", "render", "video", "stats", "sim", "evo", "farm", "robot", "core"}},
    {"app", {"report", "runs", "interop", "render", "script", "sim", "robot", "core"}},
};

// the include prefix of each third-party library, and the one subsystem that may use it
const std::map<std::string, std::string> kOwner = {
    {"Eigen/", "core"},  {"ode/", "sim"},       {"mpi.h", "farm"},      {"GL/", "render"},
    {"opencv2/", "video"}, {"png.h", "video"},  {"libavformat/", "video"}, {"libavutil/", "video"},  {"toml++/", "runs"},    {"nlohmann/", "runs"},
    {"kainjow/", "report"}, {"CLI/", "app"},     {"boost/", "stats"},
};

struct Include {
  std::string file;  // relative to src/
  int line = 0;
  std::string target;
};

// "sim" for a line `#include "sim/episode.h"`, "<ode/ode.h>" for a system include
std::string included(const std::string& line) {
  const auto hash = line.find_first_not_of(" \t");
  if (hash == std::string::npos || line.compare(hash, 8, "#include") != 0) return {};
  const auto angle = line.find('<', hash);
  if (angle != std::string::npos) return line.substr(angle, line.find('>', angle) - angle + 1);
  const auto open = line.find('"', hash);
  if (open == std::string::npos) return {};
  const auto slash = line.find('/', open);
  const auto close = line.find('"', open + 1);
  if (slash == std::string::npos || slash > close) return {};
  return line.substr(open + 1, slash - open - 1);
}

// every #include of src/, by subsystem
std::map<std::string, std::vector<Include>> all_includes() {
  const fs::path src = fs::path(ADAM_SOURCE_DIR) / "src";
  std::map<std::string, std::vector<Include>> out;
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    if (!e.is_regular_file()) continue;
    const auto ext = e.path().extension();
    if (ext != ".h" && ext != ".cpp") continue;
    const std::string rel = fs::relative(e.path(), src).string();
    const std::string sub = fs::relative(e.path(), src).begin()->string();
    std::ifstream in(e.path());
    std::string line;
    int lineno = 0;
    auto& list = out[sub];
    while (std::getline(in, line)) {
      ++lineno;
      const std::string target = included(line);
      if (!target.empty()) list.push_back({rel, lineno, target});
    }
  }
  return out;
}

TEST(Layering, IncludesFollowTheDependencyDirection) {
  int checked = 0;
  for (const auto& [sub, includes] : all_includes()) {
    const auto allowed = kAllowed.find(sub);
    ASSERT_NE(allowed, kAllowed.end()) << "src/" << sub << " is not a subsystem of the table";
    std::set<std::string> used;
    for (const auto& inc : includes) {
      if (inc.target[0] == '<' || inc.target == sub) continue;
      ++checked;
      used.insert(inc.target);
      EXPECT_TRUE(allowed->second.count(inc.target))
          << inc.file << ":" << inc.line << " includes " << inc.target << "/ but " << sub << " may not depend on "
          << inc.target;
    }
    for (const auto& dep : allowed->second)
      EXPECT_TRUE(used.count(dep)) << "the table lets " << sub << " include " << dep << "/, which it never does";
  }
  EXPECT_GT(checked, 100);
}

TEST(Layering, TheTableHasNoCycles) {
  // each subsystem may include only subsystems listed before it
  std::vector<std::string> order = {"core", "stats", "robot", "script", "sim", "evo", "farm", "render",
                                    "video", "media", "runs", "interop", "report", "app"};
  ASSERT_EQ(order.size(), kAllowed.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    for (const auto& dep : kAllowed.at(order[i])) {
      const auto at = std::find(order.begin(), order.end(), dep);
      EXPECT_LT(at - order.begin(), static_cast<long>(i)) << order[i] << " -> " << dep;
    }
}

TEST(Layering, EachLibraryStaysInTheSubsystemThatOwnsIt) {
  std::set<std::string> seen;
  for (const auto& [sub, includes] : all_includes())
    for (const auto& inc : includes) {
      if (inc.target[0] != '<') continue;
      for (const auto& [lib, owner] : kOwner) {
        if (inc.target.compare(1, lib.size(), lib) != 0) continue;
        seen.insert(lib);
        EXPECT_EQ(sub, owner) << inc.file << ":" << inc.line << " includes " << inc.target << ", which belongs to "
                              << owner;
      }
    }
  for (const auto& [lib, owner] : kOwner) EXPECT_TRUE(seen.count(lib)) << owner << " is said to own " << lib << ", unused";
}

}  // namespace
