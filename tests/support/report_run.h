#pragma once
// The run the report tests share. ctest makes it once (the report_run fixture in
// tests/CMakeLists.txt); a test binary run on its own makes it on first use.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace adam::testing {

inline std::string report_run_dir() { return ADAM_REPORT_RUN; }

/// What `adam evolve` printed when it made the run.
inline std::string report_run_log() {
  std::ifstream in(report_run_dir() + ".log");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Makes the run if it is not there; false if `adam evolve` failed.
inline bool ensure_report_run() {
  namespace fs = std::filesystem;
  const std::string dir = report_run_dir();
  if (fs::exists(dir + "/report/index.html")) return true;
  fs::remove_all(dir);
  const std::string command = std::string("'") + ADAM_BINARY + "' evolve '" + ADAM_SOURCE_DIR +
                              "/tests/data/report_run.toml' --out '" + dir + "' -q > '" + dir + ".log' 2>&1";
  return std::system(command.c_str()) == 0;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace adam::testing
