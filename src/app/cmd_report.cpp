// adam report RUN_DIR: the HTML report of a run (report/builder.h makes it, in the media
// library: app/plugins.h).

#include <chrono>
#include <ostream>

#include "app/commands.h"
#include "app/plugins.h"
#include "core/numbers.h"

namespace adam::app {

int run_report(const ReportOptions& options, std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  const auto media = media_plugin();
  if (!media) {
    err << core::format_all(media.diagnostics()) << "adam: no report was written; the run folder " << options.run_dir
        << " is as it was\n";
    return kExitInvalid;
  }
  const auto made = (*media)->make_report(options.run_dir);
  if (!made) {
    err << core::format_all(made.diagnostics()) << "adam: no report was written; the run folder " << options.run_dir
        << " is as it was (try again with: adam report " << options.run_dir << ")\n";
    return kExitInvalid;
  }
  err << core::format_all(made->notes);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << "report: " << made->index << " (" << core::format_fixed(made->movie_seconds, 1) << " s movie, made in "
      << core::format_fixed(took, 1) << " s)\n";
  return kExitOk;
}

}  // namespace adam::app
