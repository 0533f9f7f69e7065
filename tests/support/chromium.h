#pragma once
// Headless Chromium for tests, with the flags of docs/platform.md: no sandbox (tests may run
// as root), no GPU, nothing from the network, a fresh profile per call.

#include <unistd.h>

#include <filesystem>
#include <string>

#include "support/video_probe.h"

namespace adam::testing {

/// The chromium command, or empty when it is not installed.
inline std::string find_chromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const std::string path = run_command(std::string("command -v ") + name + " 2>/dev/null");
    if (!path.empty()) return path;
  }
  return {};
}

/// Runs chromium on `url` with `extra` flags ("--dump-dom", "--screenshot=F
/// --window-size=W,H"); returns what it printed on stdout. Its log (with
/// --enable-logging=stderr, the pages' console messages) goes to `log`.
inline std::string run_chromium(const std::string& chromium, const std::string& url, const std::string& extra,
                                const std::string& log = "/dev/null") {
  char tmpl[] = "/tmp/adam_chromium_XXXXXX";
  const std::string profile = mkdtemp(tmpl);
  const std::string command =
      "timeout 120 '" + chromium + "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run" +
      " --disable-background-networking --disable-component-update --disable-sync --hide-scrollbars" +
      " --autoplay-policy=no-user-gesture-required --user-data-dir='" + profile + "'" +
      " --virtual-time-budget=10000 " + extra + " '" + url + "' 2>'" + log + "'";
  std::string out = run_command(command);
  std::error_code ignored;
  std::filesystem::remove_all(profile, ignored);
  return out;
}

}  // namespace adam::testing
