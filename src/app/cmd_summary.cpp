// adam summary DIR...: the HTML summary of an experiment's runs (report/summary_builder.h
// makes it, in the media library, from what runs/summary_runs.h reads).

#include <chrono>
#include <filesystem>
#include <ostream>

#include "app/commands.h"
#include "app/plugins.h"
#include "core/numbers.h"
#include "runs/experiment_folder.h"
#include "runs/run_files.h"
#include "runs/summary_runs.h"

namespace adam::app {

int run_summary(const SummaryOptions& options, std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  // "out/x/" as "out/x", so that the runs' folders read well in messages
  std::vector<std::string> dirs;
  for (const auto& d : options.dirs) {
    const std::filesystem::path clean = std::filesystem::path(d).lexically_normal();
    dirs.push_back((clean.filename().empty() ? clean.parent_path() : clean).string());
  }
  auto runs = runs::read_summary_runs(dirs);
  if (!runs) {
    err << core::format_all(runs.diagnostics()) << "adam: no summary was written\n";
    return kExitInvalid;
  }
  std::string dir = options.out;
  for (const auto& d : dirs)
    if (dir.empty() && runs::is_experiment_folder(d)) dir = d + "/" + runs::kSummaryDir;
  if (dir.empty()) dir = std::string("out/") + runs::kSummaryDir;
  const auto media = media_plugin();  // the summary draws, so it is the media library's
  if (!media) {
    err << core::format_all(media.diagnostics()) << "adam: no summary was written\n";
    return kExitInvalid;
  }
  const auto made = (*media)->make_summary(*runs, dir);
  if (!made) {
    err << core::format_all(made.diagnostics()) << "adam: no summary was written; " << dir << " is as it was\n";
    return kExitInvalid;
  }
  std::size_t count = 0;
  for (const auto& v : runs->variants) count += v.runs.size();
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << "summary: " << made->index << " (" << count << " runs of " << runs->variants.size() << " variant"
      << (runs->variants.size() == 1 ? "" : "s") << ", made in " << core::format_fixed(took, 1) << " s)\n";
  return kExitOk;
}

}  // namespace adam::app
