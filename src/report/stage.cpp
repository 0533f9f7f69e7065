#include "report/stage.h"

#include <filesystem>

#include "core/atomic_file.h"
#include "runs/run_files.h"

namespace adam::report {

namespace fs = std::filesystem;

namespace {

core::Diagnostic fail(const std::string& path, const std::string& what) { return core::error_at(path, 0, 0, what); }

// "out/x/summary/" as "out/x/summary"
fs::path without_slash(const fs::path& dir) {
  const fs::path clean = dir.lexically_normal();
  return clean.filename().empty() ? clean.parent_path() : clean;
}

// the folder's stage, and the place its previous version waits while the stage replaces it
fs::path beside(const fs::path& dir, const char* what) {
  const fs::path last = without_slash(dir);
  return last.parent_path() / ("." + last.filename().string() + what);
}

}  // namespace

core::Result<ReportStage> ReportStage::open(const std::string& run_dir) {
  return open_folder((fs::path(run_dir) / runs::kReportDir).string());
}

core::Result<ReportStage> ReportStage::open_folder(const std::string& dir) {
  const std::string stage = beside(dir, "-partial").string();
  std::error_code ec;
  fs::remove_all(stage, ec);  // left by a report that was interrupted
  if (ec) return fail(stage, "cannot remove the unfinished report: " + ec.message());
  fs::create_directories(stage, ec);
  if (ec) return fail(stage, "cannot create the report's folder: " + ec.message());
  return ReportStage(dir, stage);
}

ReportStage::ReportStage(ReportStage&& other) noexcept
    : m_final(std::move(other.m_final)), m_stage(std::move(other.m_stage)) {
  other.m_stage.clear();
}

ReportStage::~ReportStage() {
  if (m_stage.empty()) return;
  std::error_code ignored;
  fs::remove_all(m_stage, ignored);
}

core::Result<std::string> ReportStage::path(const std::string& relative) const {
  const fs::path full = fs::path(m_stage) / relative;
  std::error_code ec;
  fs::create_directories(full.parent_path(), ec);
  if (ec) return fail(full.parent_path().string(), "cannot create the folder: " + ec.message());
  return full.string();
}

core::Result<bool> ReportStage::write(const std::string& relative, const std::string& bytes) const {
  auto full = path(relative);
  if (!full) return full.diagnostics();
  return core::write_file_atomic(*full, bytes);
}

core::Result<std::string> ReportStage::commit() {
  const fs::path final_dir = without_slash(m_final);
  const fs::path old_dir = beside(m_final, "-old");
  std::error_code ec;
  fs::remove_all(old_dir, ec);
  if (fs::exists(final_dir, ec)) {
    fs::rename(final_dir, old_dir, ec);
    if (ec) return fail(final_dir.string(), "cannot move the previous report aside: " + ec.message());
  }
  fs::rename(m_stage, final_dir, ec);
  if (ec) {
    std::error_code ignored;
    fs::rename(old_dir, final_dir, ignored);  // put the previous report back
    return fail(final_dir.string(), "cannot put the new report in place: " + ec.message());
  }
  m_stage.clear();
  fs::remove_all(old_dir, ec);
  return (final_dir / "index.html").string();
}

}  // namespace adam::report
