#include "runs/run_folder.h"

#include <filesystem>

#include "core/atomic_file.h"
#include "core/files.h"
#include "core/limits.h"
#include "core/numbers.h"
#include "runs/run_files.h"
#include "runs/run_lock.h"
#include "runs/saved_robots.h"

namespace adam::runs {

namespace fs = std::filesystem;

namespace {

core::Diagnostic fail(const std::string& path, const std::string& what) { return core::error_at(path, 0, 0, what); }

std::string in(const std::string& dir, const std::string& name) { return dir + "/" + name; }

bool is_stale_temp(const fs::directory_entry& e) {
  return e.is_regular_file() && core::is_atomic_temp_name(e.path().filename().string());
}

core::Result<bool> make_folder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fail(dir, "cannot create the folder: " + ec.message());
  return true;
}

// the checkpoint belongs to the config it was made with: config.toml must still say the
// same (a checkpoint of version 2 knows only the seed and the evolution's keys)
core::Result<bool> check_binding(const evo::Evolution& run, const RunConfig& folder, const std::string& checkpoint_path,
                                 const std::string& config_path) {
  RunConfig made_with = folder;
  if (!run.context().empty()) {
    auto bound = parse_config(run.context(), checkpoint_path + " (the config it was made with)");
    if (!bound) return bound.diagnostics();
    made_with = *bound;
  } else {
    made_with.seed = run.state().seed;
    made_with.evolution = run.state().config;
  }
  const std::vector<std::string> changed = config_differences(made_with, folder);
  if (changed.empty()) return true;
  std::string list;
  for (const auto& c : changed) list += (list.empty() ? "" : ", ") + c;
  return fail(config_path, "differs from the config " + checkpoint_path + " was made with (" + list +
                               "): a run continues only as it began; put the old values back, or start a new run "
                               "with another --out");
}

}  // namespace

void remove_stale_temp_files(const std::string& dir) {
  for (const std::string sub : {"", kBestDir, kHallOfFameDir}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(sub.empty() ? dir : in(dir, sub), ec))
      if (is_stale_temp(e)) fs::remove(e.path(), ec);
  }
}

core::Result<RunLock> create_run_folder(const std::string& dir, const RunConfig& config) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) return fail(dir, "exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) return fail(dir, "cannot create the run folder: " + ec.message());
  auto lock = RunLock::acquire(dir);
  if (!lock) return lock.diagnostics();
  // a run killed before its config was written leaves only temp files (and its lock);
  // anything else in the folder belongs to someone and is never touched
  bool only_ours = true;
  for (const auto& e : fs::directory_iterator(dir, ec))
    only_ours = only_ours && (is_stale_temp(e) || e.path().filename() == kLockFile);
  if (!only_ours) {
    if (fs::exists(in(dir, kConfigFile), ec))
      return fail(dir, "holds a run already: continue it with 'adam evolve --resume " + dir +
                           "', or choose another folder with --out");
    return fail(dir, "is not empty and holds no run: choose another folder with --out");
  }
  remove_stale_temp_files(dir);
  if (auto w = core::write_file_atomic(in(dir, kConfigFile), write_config(config)); !w) return w.diagnostics();
  return lock;
}

std::string log_csv(const std::vector<evo::LogRow>& log) {
  std::string out =
      "iteration,evaluations,best,median,mean,worst,mean_modules,diversity,invalid,failed,verified,wall_seconds\n";
  for (const auto& r : log) {
    out += std::to_string(r.iteration) + "," + std::to_string(r.evaluations) + "," + core::format_double(r.best) + "," +
           core::format_double(r.median) + "," + core::format_double(r.mean) + "," + core::format_double(r.worst) +
           "," + core::format_double(r.mean_modules) + "," + std::to_string(r.diversity) + "," +
           std::to_string(r.invalid) + "," + std::to_string(r.failed) + "," + std::to_string(r.verified) + "," +
           core::format_fixed(r.wall_seconds, 3) + "\n";
  }
  return out;
}

std::string failures_csv(const std::vector<evo::Failure>& failures) {
  std::string out = "iteration,id,reason\n";
  for (const auto& f : failures) {
    std::string reason = f.reason;
    for (char& c : reason)
      if (c == '"' || c == '\n') c = '\'';
    out += std::to_string(f.iteration) + "," + std::to_string(f.id) + ",\"" + reason + "\"\n";
  }
  return out;
}

core::Result<bool> save_run(const std::string& dir, const evo::Evolution& run, const RunRecord& record,
                            double seconds, bool final) {
  const auto& state = run.state();
  if (auto r = core::write_file_atomic(in(dir, kFailuresFile), failures_csv(state.failures)); !r) return r;
  if (auto r = core::write_file_atomic(in(dir, kLogFile), log_csv(state.log)); !r) return r;
  if (auto r = make_folder(in(dir, kBestDir)); !r) return r;
  for (const auto& best : state.bests) {
    const std::string path = in(dir, best_file(best.iteration, best.id));
    if (fs::exists(path)) continue;
    if (auto r = core::write_file_atomic(path, best_script(best, state.seed, seconds)); !r) return r;
  }
  if (final) {
    if (auto r = make_folder(in(dir, kHallOfFameDir)); !r) return r;
    int rank = 0;
    for (const evo::Individual* ind : run.top(kHallOfFame)) {
      ++rank;
      if (auto w = core::write_file_atomic(in(dir, fame_file(rank, ind->id)), fame_script(*ind, rank, seconds)); !w)
        return w;
    }
  }
  if (auto r = core::write_file_atomic(in(dir, kRecordFile), run_json(run, record)); !r) return r;
  return core::write_file_atomic(in(dir, kCheckpointFile), run.checkpoint());
}

core::Result<RunFolder> read_run_folder(const std::string& dir, Need need) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return fail(dir, "is not a run folder (no such folder)");
  const std::string config_path = in(dir, kConfigFile);
  const std::string record_path = in(dir, kRecordFile);
  const std::string checkpoint_path = in(dir, kCheckpointFile);
  if (need == Need::config && !fs::exists(config_path, ec))
    return fail(dir, std::string("holds no run to resume (no ") + kConfigFile + ")");
  if (need == Need::population)
    for (const auto& p : {config_path, record_path, checkpoint_path})
      if (!fs::exists(p, ec))
        return fail(p, "is missing: '" + dir +
                           "' is not a run folder of 'adam evolve', or the run stopped before its first checkpoint");

  RunFolder f;
  f.dir = dir;
  auto config_text = core::read_text_file(config_path, core::kMaxConfigBytes);
  if (!config_text) return config_text.diagnostics();
  f.config_text = std::move(config_text).value();
  auto config = parse_config(f.config_text, config_path);
  if (!config) return config.diagnostics();
  f.config = *config;
  // a run stopped before its first checkpoint has neither file yet: it starts over
  if (!fs::exists(checkpoint_path, ec) || !fs::exists(record_path, ec)) return f;

  auto record_text = core::read_text_file(record_path, core::kMaxRecordBytes);
  if (!record_text) return record_text.diagnostics();
  f.record_text = std::move(record_text).value();
  auto record = parse_run_json(f.record_text, record_path);
  if (!record) return record.diagnostics();
  f.record = std::move(record).value();
  auto bytes = core::read_text_file(checkpoint_path, core::kMaxCheckpointBytes);
  if (!bytes) return bytes.diagnostics();
  auto run = evo::Evolution::restore(*bytes, checkpoint_path);
  if (!run) return run.diagnostics();
  if (need == Need::population && !run->initialized()) return fail(checkpoint_path, "holds no evaluated population yet");
  if (auto bound = check_binding(*run, f.config, checkpoint_path, config_path); !bound) return bound.diagnostics();
  f.run.emplace(std::move(run).value());
  return f;
}

}  // namespace adam::runs
