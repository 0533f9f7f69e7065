#pragma once
// The report's own folder: files are staged in RUN/.report-partial and the finished folder
// replaces RUN/report in one rename, so a report that fails half way leaves the previous
// one (or none) in place. A summary's folder DIR is staged the same way, in .DIR-partial
// beside it.

#include <string>

#include "core/result.h"

namespace adam::report {

/// The folder a report is written into before it replaces `RUN/report`.
class ReportStage {
 public:
  /// Empties (or makes) RUN/.report-partial.
  static core::Result<ReportStage> open(const std::string& run_dir);
  /// Empties (or makes) the stage of the folder `dir`: .NAME-partial beside it.
  static core::Result<ReportStage> open_folder(const std::string& dir);

  /// The staged folder.
  const std::string& folder() const { return m_stage; }
  /// The full path of `relative` inside the staged folder; its folder is created.
  core::Result<std::string> path(const std::string& relative) const;
  /// Writes `bytes` to `relative` inside the staged folder.
  core::Result<bool> write(const std::string& relative, const std::string& bytes) const;

  /// Puts the staged folder in place of RUN/report (or DIR); returns its index.html.
  core::Result<std::string> commit();
  /// Removes the staged folder (if not committed).
  ~ReportStage();

  ReportStage(ReportStage&& other) noexcept;
  ReportStage& operator=(ReportStage&&) = delete;
  ReportStage(const ReportStage&) = delete;

 private:
  ReportStage(std::string final_dir, std::string stage) : m_final(std::move(final_dir)), m_stage(std::move(stage)) {}
  std::string m_final;  ///< the folder the stage becomes
  std::string m_stage;  ///< empty once committed or moved from
};

}  // namespace adam::report
