#pragma once
// A run folder read back for its report, and the report's own folder: files are staged
// in RUN/.report-partial and the finished folder replaces RUN/report in one rename, so a
// report that fails half way leaves the previous one (or none) in place.

#include <string>
#include <vector>

#include "app/config.h"
#include "app/run_folder.h"
#include "core/result.h"
#include "evo/evolution.h"
#include "report/page.h"

namespace adam::app {

inline constexpr const char* kReportDir = "report";

/// What the report needs of a run folder: its config, its record and its state.
struct RunFolder {
  std::string dir;
  std::string config_text;                ///< config.toml as it stands
  RunConfig config;
  std::string run_json;                   ///< run.json as it stands
  report::RunFacts facts;                 ///< from run.json and the state
  std::vector<BaselineResult> baselines;  ///< from run.json
  evo::Evolution run;                     ///< restored from checkpoint.bin
};

/// Reads config.toml, run.json and checkpoint.bin of `dir`; a diagnostic names the file
/// that is missing or broken.
core::Result<RunFolder> read_run_folder(const std::string& dir);

/// The folder a report is written into before it replaces `RUN/report`.
class ReportStage {
 public:
  /// Empties (or makes) RUN/.report-partial.
  static core::Result<ReportStage> open(const std::string& run_dir);

  /// The staged folder.
  const std::string& folder() const { return m_stage; }
  /// The full path of `relative` inside the staged folder; its folder is created.
  core::Result<std::string> path(const std::string& relative) const;
  /// Writes `bytes` to `relative` inside the staged folder.
  core::Result<bool> write(const std::string& relative, const std::string& bytes) const;

  /// Puts the staged folder in place of RUN/report; returns RUN/report/index.html.
  core::Result<std::string> commit();
  /// Removes the staged folder (if not committed).
  ~ReportStage();

  ReportStage(ReportStage&& other) noexcept;
  ReportStage& operator=(ReportStage&&) = delete;
  ReportStage(const ReportStage&) = delete;

 private:
  ReportStage(std::string run_dir, std::string stage) : m_run_dir(std::move(run_dir)), m_stage(std::move(stage)) {}
  std::string m_run_dir;
  std::string m_stage;  ///< empty once committed or moved from
};

}  // namespace adam::app
