#include <ostream>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/files.h"
#include "core/limits.h"
#include "script/script.h"

namespace adam::app {

int run_fmt(const FmtOptions& options, std::ostream& out, std::ostream& err) {
  if (options.in_place && options.file == core::kStandardInput) {
    err << "adam fmt: -i rewrites a file; standard input has none (print the canonical form instead)\n";
    return kExitUsage;
  }
  const auto text = core::read_text_file(options.file, core::kMaxScriptBytes);
  if (!text) return fail(err, text.diagnostics());
  const auto canonical = script::format(*text, core::display_name(options.file));
  if (!canonical) return fail(err, canonical.diagnostics());
  if (options.check) {
    if (*canonical == *text) return kExitOk;
    err << options.file << ": not in canonical form (run 'adam fmt -i " << options.file << "')\n";
    return kExitInvalid;
  }
  if (!options.in_place) {
    out << *canonical;
    return kExitOk;
  }
  if (*canonical == *text) return kExitOk;
  const auto written = core::write_file_atomic(options.file, *canonical);
  if (!written) return fail(err, written.diagnostics());
  return kExitOk;
}

}  // namespace adam::app
