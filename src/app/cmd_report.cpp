// adam report RUN_DIR: the HTML report of a run (report/builder.h makes it, in the media
// library: app/plugins.h).

#include <chrono>
#include <filesystem>
#include <ostream>
#include <string>

#include "app/commands.h"
#include "app/plugins.h"
#include "core/interrupt_guard.h"
#include "core/numbers.h"
#include "runs/run_lock.h"

namespace adam::app {

namespace {

// "5 dossiers in 2 worker processes, ", "1 dossier, " or nothing
std::string dossiers_made(int dossiers, int workers) {
  if (dossiers == 0) return "";
  std::string s = std::to_string(dossiers) + (dossiers == 1 ? " dossier" : " dossiers");
  if (workers > 0) s += " in " + std::to_string(workers) + (workers == 1 ? " worker process" : " worker processes");
  return s + ", ";
}

}  // namespace

int write_report(const std::string& dir, std::ostream& out, std::ostream& err, bool timelapse, int dossiers) {
  const auto start = std::chrono::steady_clock::now();
  const auto media = media_plugin();
  if (!media) {
    err << core::format_all(media.diagnostics()) << "adam: no report was written; the run folder " << dir
        << " is as it was\n";
    return kExitInvalid;
  }
  const auto made = (*media)->make_report(dir, report::ReportOptions{timelapse, dossiers});
  if (!made) {
    err << core::format_all(made.diagnostics()) << "adam: no report was written; the run folder " << dir
        << " is as it was (try again with: adam report " << dir << ")\n";
    return core::InterruptGuard::interrupted() ? 128 + core::InterruptGuard::signal_number() : kExitInvalid;
  }
  err << core::format_all(made->notes);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << "report: " << made->index << " (" << core::format_fixed(made->movie_seconds, 1) << " s movie, "
      << dossiers_made(made->dossiers, made->dossier_workers) << "made in " << core::format_fixed(took, 1) << " s)\n";
  return kExitOk;
}

int run_report(const ReportOptions& options, std::ostream& out, std::ostream& err) {
  core::InterruptGuard interrupt;
  std::error_code ec;
  if (std::filesystem::is_directory(options.run_dir, ec)) {
    // one process at a time in a run folder
    auto lock = runs::RunLock::acquire(options.run_dir);
    if (!lock) return fail(err, lock.diagnostics());
    // a minute's work on 2 cores: say what is coming
    err << "writing the report of " << options.run_dir
        << (options.dossiers > 0 ? " with the dossiers of the hall of fame's first " + std::to_string(options.dossiers) +
                                       " robots and their race"
                                 : std::string(" without dossiers"))
        << (options.no_timelapse ? "" : ", and the timelapse") << "\n";
    return write_report(options.run_dir, out, err, !options.no_timelapse, options.dossiers);
  }
  return write_report(options.run_dir, out, err);  // says that it is no run folder
}

}  // namespace adam::app
