#pragma once
// Firefox for tests, in a virtual X display: headless Firefox finds no WebGL without a GPU,
// while on Xvfb it draws through Mesa's llvmpipe (docs/platform.md). A fresh profile per
// call prints the pages' console on stdout and keeps Firefox off the network.

#include <fstream>
#include <string>

#include "support/files.h"
#include "support/video_probe.h"

namespace adam::testing {

/// The Firefox command, or empty when it or xvfb-run is not installed.
inline std::string find_firefox() {
  if (run_command("command -v xvfb-run 2>/dev/null").empty()) return {};
  for (const char* name : {"firefox-esr", "firefox"}) {
    const std::string path = run_command(std::string("command -v ") + name + " 2>/dev/null");
    if (!path.empty()) return path;
  }
  return {};
}

/// Runs Firefox on `url` until a line of its stdout holds `until` (or 90 s have passed),
/// then closes it and returns that stdout, where the pages' console.log lines read
/// `console.log: "…"`. Its stderr goes to `log`.
inline std::string run_firefox(const std::string& firefox, const std::string& url, const std::string& until,
                               const std::string& log) {
  const TempDir folder;
  const std::string& profile = folder.path();
  std::ofstream(profile + "/user.js") << R"(user_pref("devtools.console.stdout.content", true);
user_pref("browser.shell.checkDefaultBrowser", false);
user_pref("browser.startup.homepage_override.mstone", "ignore");
user_pref("datareporting.policy.dataSubmissionEnabled", false);
user_pref("toolkit.telemetry.reportingpolicy.firstRun", false);
user_pref("app.update.enabled", false);
user_pref("app.normandy.enabled", false);
user_pref("extensions.update.enabled", false);
user_pref("services.settings.server", "data:,");
user_pref("messaging-system.rsexperimentloader.enabled", false);
user_pref("browser.newtabpage.enabled", false);
user_pref("network.proxy.type", 0);
)";
  const std::string out = profile + "/stdout";
  // Firefox, xvfb-run's child, is closed alone, so that xvfb-run then stops its X server
  const std::string command = "LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s '-screen 0 1280x800x24' '" + firefox +
                              "' --no-remote --profile '" + profile + "' '" + url + "' >'" + out + "' 2>'" + log +
                              "' & run=$!; for i in $(seq 180); do grep -qF '" + until + "' '" + out +
                              "' && break; kill -0 $run 2>/dev/null || break; sleep 0.5; done; pkill -P $run -f firefox; wait $run";
  run_command(command);
  return read_file(out);
}

}  // namespace adam::testing
