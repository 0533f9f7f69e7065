#include "app/run_folder.h"

#include <sys/utsname.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/files.h"
#include "core/atomic_file.h"
#include "core/numbers.h"
#include "evo/process_pool.h"
#include "script/printer.h"

namespace adam::app {

namespace fs = std::filesystem;

namespace {

core::Diagnostic fail(const std::string& path, const std::string& what) { return core::error_at(path, 0, 0, what); }

nlohmann::json machine() {
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  struct utsname u {};
  ::uname(&u);
  return {{"hostname", host},
          {"cpus", evo::processor_count()},
          {"system", std::string(u.sysname) + " " + u.release + " " + u.machine}};
}

core::Result<bool> write(const std::string& path, const std::string& text) { return write_text_file(path, text); }

bool is_stale_temp(const fs::directory_entry& e) {
  return e.is_regular_file() && core::is_atomic_temp_name(e.path().filename().string());
}

}  // namespace

std::string zero_padded(std::uint64_t v, int width) {
  std::string s = std::to_string(v);
  return std::string(s.size() < static_cast<std::size_t>(width) ? static_cast<std::size_t>(width) - s.size() : 0, '0') + s;
}

std::string fitness_line(double fitness, double seconds) {
  return "fitness " + core::format_double(fitness) + " m: the distance covered in " + core::format_double(seconds) + " s";
}

std::string fame_script(const evo::Individual& ind, int rank, double seconds) {
  return robot_script(ind.robot, "fame_" + std::to_string(ind.id),
                      {"rank " + std::to_string(rank) + " of the final population", fitness_line(ind.fitness, seconds),
                       "id " + std::to_string(ind.id) + ", born in iteration " + std::to_string(ind.born) + " by " +
                           std::string(evo::operator_name(ind.op))});
}

void remove_stale_temp_files(const std::string& dir) {
  for (const std::string sub : {"", "/best", "/hall_of_fame"}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir + sub, ec))
      if (is_stale_temp(e)) fs::remove(e.path(), ec);
  }
}

core::Result<bool> create_run_folder(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) return fail(dir, "exists and is not a folder");
    // a run killed before its config was written leaves only temp files; anything else
    // in the folder belongs to someone and is never touched
    bool only_temps = true;
    for (const auto& e : fs::directory_iterator(dir, ec)) only_temps = only_temps && is_stale_temp(e);
    if (!only_temps)
      return fail(dir, "is not empty: continue that run with 'adam evolve --resume " + dir +
                           "', or choose another folder with --out");
    remove_stale_temp_files(dir);
  }
  fs::create_directories(dir, ec);
  if (ec) return fail(dir, "cannot create the run folder: " + ec.message());
  return true;
}

std::string log_csv(const std::vector<evo::LogRow>& log) {
  std::string out =
      "iteration,evaluations,best,median,mean,worst,mean_modules,diversity,invalid,failed,wall_seconds\n";
  for (const auto& r : log) {
    out += std::to_string(r.iteration) + "," + std::to_string(r.evaluations) + "," + core::format_double(r.best) + "," +
           core::format_double(r.median) + "," + core::format_double(r.mean) + "," + core::format_double(r.worst) +
           "," + core::format_double(r.mean_modules) + "," + std::to_string(r.diversity) + "," +
           std::to_string(r.invalid) + "," + std::to_string(r.failed) + "," + core::format_fixed(r.wall_seconds, 3) +
           "\n";
  }
  return out;
}

std::string best_file(const evo::NewBest& best) {
  return "best/" + zero_padded(static_cast<std::uint64_t>(best.iteration), 4) + "_id" + zero_padded(best.id, 6) + ".adam";
}

std::string robot_script(const robot::Robot& robot, const std::string& name, std::vector<std::string> comments) {
  robot::Robot named = robot;
  named.name = name;
  return script::print_robot(named, std::move(comments));
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm {};
  ::gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string run_json(const evo::Evolution& run, const RunContext& context) {
  const auto& state = run.state();
  const RunClock& clock = context.clock;
  nlohmann::json j;
  j["config"] = context.config_name;
  j["seed"] = state.seed;
  j["version"] = ADAM_VERSION;
  j["machine"] = machine();
  j["workers"] = clock.workers;
  j["started"] = clock.started;
  j["ended"] = clock.ended.empty() ? nlohmann::json(nullptr) : nlohmann::json(clock.ended);
  j["sessions"] = clock.sessions;
  j["wall_seconds"] = clock.wall_seconds;
  j["iterations"] = state.iteration;
  j["iterations_planned"] = state.config.iterations;
  j["finished"] = run.finished();
  j["evaluations"] = state.evaluations;
  j["evaluations_per_second"] = clock.wall_seconds > 0 ? static_cast<double>(state.evaluations) / clock.wall_seconds : 0.0;
  int invalid = 0, failed = 0;
  for (const auto& r : state.log) {
    invalid += r.invalid;
    failed += r.failed;
  }
  j["invalid_children"] = invalid;
  j["failed_evaluations"] = failed;
  nlohmann::json b = nlohmann::json::object();
  for (const auto& base : context.baselines)
    b[base.name] = {{"fitness", base.fitness}, {"failure", base.failure}};
  j["baselines"] = b;
  if (!state.bests.empty()) {
    const auto& best = state.bests.back();
    j["best"] = {{"id", best.id}, {"fitness", best.fitness}, {"iteration", best.iteration}, {"file", best_file(best)}};
  }
  return j.dump(2) + "\n";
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

core::Result<bool> save_run(const std::string& dir, const evo::Evolution& run, const RunContext& context, bool final) {
  const auto& state = run.state();
  if (auto r = write(dir + "/failures.csv", failures_csv(state.failures)); !r) return r;
  if (auto r = write(dir + "/log.csv", log_csv(state.log)); !r) return r;
  std::error_code ec;
  fs::create_directories(dir + "/best", ec);
  if (ec) return fail(dir + "/best", "cannot create the folder: " + ec.message());
  for (const auto& best : state.bests) {
    const std::string path = dir + "/" + best_file(best);
    if (fs::exists(path)) continue;
    const std::string text = robot_script(
        best.robot, "best_" + std::to_string(best.id),
        {fitness_line(best.fitness, context.seconds),
         "id " + std::to_string(best.id) + ", the best so far from iteration " + std::to_string(best.iteration),
         "seed " + std::to_string(state.seed) + "; check with: adam simulate THIS_FILE --config config.toml"});
    if (auto r = write(path, text); !r) return r;
  }
  if (final) {
    fs::create_directories(dir + "/hall_of_fame", ec);
    if (ec) return fail(dir + "/hall_of_fame", "cannot create the folder: " + ec.message());
    const auto ranking = run.ranking();
    const int n = std::min<int>(kHallOfFame, static_cast<int>(ranking.order.size()));
    for (int r = 0; r < n; ++r) {
      const auto& ind = run.population()[static_cast<std::size_t>(ranking.order[static_cast<std::size_t>(r)])];
      const std::string path =
          dir + "/hall_of_fame/" + zero_padded(static_cast<std::uint64_t>(r + 1), 2) + "_id" + zero_padded(ind.id, 6) + ".adam";
      const std::string text = fame_script(ind, r + 1, context.seconds);
      if (auto w = write(path, text); !w) return w;
    }
  }
  if (auto r = write(dir + "/run.json", run_json(run, context)); !r) return r;
  return write(dir + "/" + kCheckpointFile, run.checkpoint());
}

core::Result<RunContext> read_context(const std::string& text, const std::string& file) {
  try {
    const auto j = nlohmann::json::parse(text);
    RunContext c;
    c.config_name = j.at("config").get<std::string>();
    for (const auto& [name, b] : j.at("baselines").items())
      c.baselines.push_back({name, b.at("fitness").get<double>(), b.at("failure").get<std::string>()});
    c.clock.started = j.at("started").get<std::string>();
    c.clock.sessions = j.at("sessions").get<int>();
    // what the last session left; a resumed session writes its own
    c.clock.ended = j.at("ended").is_string() ? j["ended"].get<std::string>() : "";
    c.clock.wall_seconds = j.at("wall_seconds").get<double>();
    c.clock.workers = j.at("workers").get<int>();
    return c;
  } catch (const std::exception& e) {
    return core::error_at(file, 0, 0, std::string("cannot read the run's record: ") + e.what());
  }
}

}  // namespace adam::app
