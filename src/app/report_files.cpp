#include "app/report_files.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/files.h"

namespace adam::app {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStageDir = ".report-partial";
constexpr const char* kOldDir = ".report-old";

core::Diagnostic fail(const std::string& path, const std::string& what) { return core::error_at(path, 0, 0, what); }

std::string machine_text(const nlohmann::json& m) {
  std::string out = m.value("hostname", std::string("unknown host"));
  if (m.contains("cpus")) out += " \u00b7 " + std::to_string(m["cpus"].get<int>()) + " CPUs";
  if (m.contains("system")) out += " \u00b7 " + m["system"].get<std::string>();
  return out;
}

// run.json's record (read_context's part, and what only the report shows)
core::Result<bool> read_record(const std::string& text, const std::string& file, RunFolder& f) {
  auto context = read_context(text, file);
  if (!context) return context.diagnostics();
  report::RunFacts& x = f.facts;
  x.name = context->config_name;
  x.started = context->clock.started;
  x.ended = context->clock.ended;
  x.wall_seconds = context->clock.wall_seconds;
  x.workers = context->clock.workers;
  x.sessions = context->clock.sessions;
  f.baselines = std::move(context->baselines);
  try {
    const auto j = nlohmann::json::parse(text);
    x.version = j.value("version", std::string("unknown"));
    x.machine = j.contains("machine") ? machine_text(j["machine"]) : "unknown";
    x.evaluations_per_second = j.value("evaluations_per_second", 0.0);
    return true;
  } catch (const std::exception& e) {
    return fail(file, std::string("cannot read the run's record: ") + e.what());
  }
}

}  // namespace

core::Result<RunFolder> read_run_folder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return fail(dir, "is not a run folder (no such folder)");
  const std::string config_path = dir + "/" + kConfigFile;
  const std::string json_path = dir + "/run.json";
  const std::string checkpoint_path = dir + "/" + kCheckpointFile;
  for (const auto& p : {config_path, json_path, checkpoint_path})
    if (!fs::exists(p, ec))
      return fail(p, "is missing: '" + dir + "' is not a run folder of 'adam evolve', or the run stopped before its first checkpoint");

  auto config_text = read_text_file(config_path);
  if (!config_text) return config_text.diagnostics();
  auto config = parse_config(*config_text, config_path);
  if (!config) return config.diagnostics();
  auto json = read_text_file(json_path);
  if (!json) return json.diagnostics();
  auto bytes = read_text_file(checkpoint_path);
  if (!bytes) return bytes.diagnostics();
  auto run = evo::Evolution::restore(*bytes, checkpoint_path);
  if (!run) return run.diagnostics();
  if (!run->initialized()) return fail(checkpoint_path, "holds no evaluated population yet");

  RunFolder f{dir, *config_text, *config, *json, {}, {}, std::move(run).value()};
  if (auto r = read_record(f.run_json, json_path, f); !r) return r.diagnostics();
  const auto& state = f.run.state();
  f.facts.seed = state.seed;
  f.facts.config_text = f.config_text;
  f.facts.evaluations = state.evaluations;
  f.facts.iterations = state.iteration;
  f.facts.iterations_planned = state.config.iterations;
  f.facts.population = state.config.population;
  for (const auto& row : state.log) {
    f.facts.invalid_children += row.invalid;
    f.facts.failed_evaluations += row.failed;
  }
  return f;
}

core::Result<ReportStage> ReportStage::open(const std::string& run_dir) {
  const std::string stage = (fs::path(run_dir) / kStageDir).string();
  std::error_code ec;
  fs::remove_all(stage, ec);  // left by a report that was interrupted
  if (ec) return fail(stage, "cannot remove the unfinished report: " + ec.message());
  fs::create_directories(stage, ec);
  if (ec) return fail(stage, "cannot create the report's folder: " + ec.message());
  return ReportStage(run_dir, stage);
}

ReportStage::ReportStage(ReportStage&& other) noexcept
    : m_run_dir(std::move(other.m_run_dir)), m_stage(std::move(other.m_stage)) {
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
  return write_text_file(*full, bytes);
}

core::Result<std::string> ReportStage::commit() {
  const fs::path final_dir = fs::path(m_run_dir) / kReportDir;
  const fs::path old_dir = fs::path(m_run_dir) / kOldDir;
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

}  // namespace adam::app
