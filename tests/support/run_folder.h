#pragma once
// Running `adam evolve` as the user does (a child process), and comparing run folders.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "support/files.h"

namespace adam::testing {

/// A small, fast run: every feature, a few seconds in all.
inline const char* kTinyConfig = R"(seed = 11
[evolution]
population = 10
iterations = 6
verify_top = 2  # of the default 10 a population of 10 would verify nearly every child
workers = 2
[simulation]
seconds = 1.5
settle = 0.5
)";

/// Starts `adam ARGS...` (or another build of it, `binary`) with stdout and stderr into
/// `log`; returns its pid.
inline pid_t start_adam(const std::vector<std::string>& args, const std::string& log,
                        const std::vector<std::string>& env = {}, const std::string& binary = ADAM_BINARY,
                        bool own_group = false) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (own_group) setpgid(0, 0);  // so that kill(-pid, ...) reaches it and its workers
    for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> argv;
    std::string bin = binary;
    argv.push_back(bin.data());
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

/// Waits for `pid`; its exit code, or 128 + signal.
inline int wait_adam(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline int run_adam(const std::vector<std::string>& args, const std::string& log,
                    const std::vector<std::string>& env = {}, const std::string& binary = ADAM_BINARY) {
  return wait_adam(start_adam(args, log, env, binary));
}

/// log.csv without its last column (wall seconds, the one thing that depends on time).
inline std::string log_without_time(const std::string& csv) {
  std::string out;
  std::size_t start = 0;
  while (start < csv.size()) {
    const std::size_t end = csv.find('\n', start);
    const std::string line = csv.substr(start, end - start);
    out += line.substr(0, line.rfind(',')) + "\n";
    start = end == std::string::npos ? csv.size() : end + 1;
  }
  return out;
}

/// Every file of a run folder that must not depend on timing, by relative path:
/// log.csv without its time column, the scripts, failures.csv and config.toml.
inline std::map<std::string, std::string> comparable_files(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = std::filesystem::relative(e.path(), dir).string();
    if (rel == "run.json" || rel == "checkpoint.bin" || rel.rfind("report/", 0) == 0) continue;
    const std::string text = read_file(e.path());
    files[rel] = rel == "log.csv" ? log_without_time(text) : text;
  }
  return files;
}

/// The paths whose contents differ between two sets of files, for a short message.
inline std::string differences(const std::map<std::string, std::string>& a,
                               const std::map<std::string, std::string>& b) {
  std::string out;
  for (const auto& [path, text] : a) {
    const auto it = b.find(path);
    if (it == b.end()) out += "only in the first: " + path + "\n";
    else if (it->second != text) out += "differs: " + path + "\n";
  }
  for (const auto& [path, text] : b)
    if (!a.count(path)) out += "only in the second: " + path + "\n";
  return out;
}

}  // namespace adam::testing
