#include "runs/summary_runs.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "core/numbers.h"
#include "robot/stats.h"
#include "runs/experiment_folder.h"
#include "runs/run_files.h"
#include "runs/run_folder.h"

namespace adam::runs {

namespace fs = std::filesystem;

namespace {

core::Diagnostic fail(const std::string& path, const std::string& what) { return core::error_at(path, 0, 0, what); }

// a run found in one of the folders given, with the variant it belongs to
struct Found {
  std::string variant;
  std::vector<std::string> keys;  // the variant's keys, when an experiment declares them
  RunDigest run;
};

// the keys in which `a` and `b` differ that tell runs apart (the worker count changes no
// result), with their values as TOML writes them
struct Difference {
  std::string key, a, b;
};

std::vector<Difference> differences(const RunConfig& a, const RunConfig& b) {
  const auto va = config_values(a);
  const auto vb = config_values(b);
  std::vector<Difference> out;
  for (std::size_t i = 0; i < va.size(); ++i)
    if (va[i].value != vb[i].value && va[i].key != "evolution.workers")
      out.push_back({va[i].key, toml_number(va[i].value, va[i].integer), toml_number(vb[i].value, vb[i].integer)});
  return out;
}

RunDigest digest(const RunFolder& f) {
  const evo::Evolution& run = *f.run;
  RunDigest d;
  d.dir = f.dir;
  d.seed = run.state().seed;
  d.config = f.config;
  d.record = f.record;
  d.log = run.log();
  const evo::Individual& best = run.best();
  d.best_id = best.id;
  d.best = best.fitness;
  d.best_found = best.born;
  for (const auto& b : run.bests())
    if (b.id == best.id) d.best_found = b.iteration;
  d.winner = best.robot;
  d.body = morphology(best.robot, f.config.evolution.geometry);
  const double seconds = f.config.simulation.seconds;
  d.speed = d.body.body_length > 0 && seconds > 0 ? best.fitness / seconds / d.body.body_length : 0.0;
  d.evaluations = run.state().evaluations;
  d.iterations = run.iteration();
  // the winner's verdict, when the run verified its hall of fame at its end (run.json)
  for (const auto& v : f.record.hall_of_fame)
    if (v.id == best.id) d.verdict = v.robust ? "robust" : "fragile";
  return d;
}

// a finished run's digest; `finish` says how to finish one that is not
core::Result<RunDigest> read_finished_run(const std::string& dir, const std::string& finish) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return fail(dir, "is not a run folder (no such folder); " + finish);
  if (!fs::exists(dir + "/" + kConfigFile, ec))
    return fail(dir, std::string("is neither an experiment folder (no ") + kExperimentFile + ") nor a run folder (no " +
                         kConfigFile + ")");
  if (!fs::exists(dir + "/" + kCheckpointFile, ec))
    return fail(dir, "is not a finished run: it stopped before its first checkpoint; " + finish);
  auto folder = read_run_folder(dir, Need::population);
  if (!folder) return folder.diagnostics();
  const evo::Evolution& run = *folder->run;
  if (!run.finished())
    return fail(dir, "is not a finished run: iteration " + std::to_string(run.iteration()) + " of " +
                         std::to_string(run.config().iterations) + "; " + finish);
  return digest(*folder);
}

void add(core::Diagnostics& into, const core::Diagnostics& more) { into.insert(into.end(), more.begin(), more.end()); }

// the runs of an experiment folder, each checked against the config its variant gives it
void read_experiment(const std::string& dir, std::vector<Found>& found, SummaryRuns& out, core::Diagnostics& problems) {
  auto experiment = read_experiment_folder(dir);
  if (!experiment) return add(problems, experiment.diagnostics());
  out.experiment_files.push_back(dir + "/" + kExperimentFile);
  if (!out.title.empty()) out.title += " + ";
  out.title += experiment->name;
  const std::string finish = "finish the experiment with 'adam experiment --resume " + dir + "'";
  for (const std::uint64_t seed : experiment->seeds)
    for (const Variant& v : experiment->variants) {
      const std::string run_dir = experiment_run_dir(dir, v, seed);
      auto run = read_finished_run(run_dir, finish);
      if (!run) {
        add(problems, run.diagnostics());
        continue;
      }
      const std::size_t before = problems.size();
      if (run->seed != seed)
        problems.push_back(fail(run_dir + "/" + kConfigFile, "seed is " + std::to_string(run->seed) +
                                                                 ", but the folder is seed " + std::to_string(seed) +
                                                                 "'s of variant '" + v.name + "'"));
      for (const auto& d : differences(run->config, run_config(v, seed)))
        problems.push_back(fail(run_dir + "/" + kConfigFile,
                                d.key + " is " + d.a + ", but variant '" + v.name + "' of " + dir + "/" + kExperimentFile +
                                    " runs with " + d.b + ": a run of an experiment has its variant's config"));
      if (problems.size() == before) found.push_back({v.name, v.keys, std::move(run).value()});
    }
}

// runs grouped by variant, in the order first found; the runs of a group checked to
// differ in their seeds alone
std::vector<VariantRuns> group(std::vector<Found>& found, core::Diagnostics& problems) {
  std::vector<VariantRuns> groups;
  std::map<std::string, std::size_t> index;
  std::map<std::string, std::string> first_dir;  // canonical folder -> as given
  for (auto& f : found) {
    const std::string canonical = fs::weakly_canonical(f.run.dir).string();
    if (const auto seen = first_dir.find(canonical); seen != first_dir.end()) {
      problems.push_back(fail(f.run.dir, "is given twice (also as " + seen->second + ")"));
      continue;
    }
    first_dir[canonical] = f.run.dir;
    auto [at, added] = index.emplace(f.variant, groups.size());
    if (added) groups.push_back({f.variant, {}, f.run.config, {}});
    VariantRuns& g = groups[at->second];
    for (const auto& key : f.keys)
      if (std::find(g.keys.begin(), g.keys.end(), key) == g.keys.end()) g.keys.push_back(key);
    if (!g.runs.empty()) {
      const RunDigest& ref = g.runs.front();
      for (const auto& d : differences(f.run.config, ref.config))
        problems.push_back(fail(f.run.dir + "/" + kConfigFile, d.key + " is " + d.a + ", but " + d.b + " in " + ref.dir +
                                                                   ": the runs of variant '" + g.name +
                                                                   "' may differ only in their seed"));
      for (const auto& other : g.runs)
        if (other.seed == f.run.seed)
          problems.push_back(fail(f.run.dir, "is seed " + std::to_string(f.run.seed) + " of variant '" + g.name +
                                                 "' again (also " + other.dir + ")"));
    }
    g.runs.push_back(std::move(f.run));
  }
  for (auto& g : groups)
    std::stable_sort(g.runs.begin(), g.runs.end(), [](const RunDigest& a, const RunDigest& b) { return a.seed < b.seed; });
  return groups;
}

// for variants that declare no keys (run folders): the keys they differ in from the others
void derive_keys(std::vector<VariantRuns>& groups) {
  for (auto& g : groups) {
    if (!g.keys.empty()) continue;
    for (const auto& other : groups) {
      if (&other == &g) continue;
      for (const auto& d : differences(g.config, other.config))
        if (std::find(g.keys.begin(), g.keys.end(), d.key) == g.keys.end()) g.keys.push_back(d.key);
    }
  }
}

}  // namespace

Morphology morphology(const robot::Robot& robot, const robot::Geometry& geometry) {
  Morphology m;
  const robot::Stats stats = robot::compute_stats(robot, robot::assemble(robot, geometry), geometry);
  m.modules = stats.modules;
  m.kinds = stats.modules_by_kind;
  std::vector<int> joined(robot.modules.size(), 0);  // modules each one is attached to
  for (std::size_t i = 1; i < robot.modules.size(); ++i) {
    ++joined[i];
    ++joined[static_cast<std::size_t>(robot.modules[i].parent)];
  }
  m.limbs = static_cast<int>(std::count(joined.begin(), joined.end(), 1));
  const core::Vec3 size = stats.size();
  m.body_length = std::max(size.x(), size.y());
  return m;
}

core::Result<SummaryRuns> read_summary_runs(const std::vector<std::string>& dirs) {
  if (dirs.empty()) return fail("", "no folders to summarise");
  SummaryRuns out;
  std::vector<Found> found;
  core::Diagnostics problems;
  std::vector<std::string> loose_names;
  for (const auto& dir : dirs) {
    if (is_experiment_folder(dir)) {
      read_experiment(dir, found, out, problems);
      continue;
    }
    auto run = read_finished_run(dir, "finish it with 'adam evolve --resume " + dir + "'");
    if (!run) {
      add(problems, run.diagnostics());
      continue;
    }
    const std::string name = run->record.config_name;
    if (std::find(loose_names.begin(), loose_names.end(), name) == loose_names.end()) loose_names.push_back(name);
    found.push_back({name, {}, std::move(run).value()});
  }
  out.variants = group(found, problems);
  if (!problems.empty()) return problems;
  derive_keys(out.variants);
  for (const auto& name : loose_names) out.title += (out.title.empty() ? "" : " + ") + name;
  return out;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string summary_csv(const SummaryRuns& runs, const std::string& from) {
  std::string out =
      "variant,seed,best,evaluations,wall_seconds,iterations,modules,rigid,elastic,powered,limbs,body_length,"
      "speed_body_lengths_per_s,verdict,folder\n";
  const fs::path base = fs::weakly_canonical(from);
  for (const auto& v : runs.variants)
    for (const auto& r : v.runs) {
      const auto& k = r.body.kinds;
      out += csv_field(v.name) + "," + std::to_string(r.seed) + "," + core::format_double(r.best) + "," +
             std::to_string(r.evaluations) + "," + core::format_fixed(r.record.clock.wall_seconds, 3) + "," +
             std::to_string(r.iterations) + "," + std::to_string(r.body.modules) + "," +
             std::to_string(k[static_cast<int>(robot::Kind::rigid)]) + "," +
             std::to_string(k[static_cast<int>(robot::Kind::elastic)]) + "," +
             std::to_string(k[static_cast<int>(robot::Kind::powered)]) + "," + std::to_string(r.body.limbs) + "," +
             core::format_double(r.body.body_length) + "," + core::format_double(r.speed) + "," + csv_field(r.verdict) +
             "," + csv_field(fs::weakly_canonical(r.dir).lexically_relative(base).string()) + "\n";
    }
  return out;
}

std::string curves_csv(const SummaryRuns& runs) {
  std::string out = "variant,seed,iteration,evaluations,best,median,mean\n";
  for (const auto& v : runs.variants)
    for (const auto& r : v.runs)
      for (const auto& row : r.log)
        out += csv_field(v.name) + "," + std::to_string(r.seed) + "," + std::to_string(row.iteration) + "," +
               std::to_string(row.evaluations) + "," + core::format_double(row.best) + "," +
               core::format_double(row.median) + "," + core::format_double(row.mean) + "\n";
  return out;
}

}  // namespace adam::runs
