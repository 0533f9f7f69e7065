#include "runs/run_record.h"

#include <nlohmann/json.hpp>

#include "core/interrupt.h"
#include "core/version.h"
#include "runs/run_files.h"
#include "sim/verify.h"

namespace adam::runs {

FameVerdict verify_fame(const evo::Individual& individual, int rank, const sim::Settings& settings) {
  const sim::Verification v = sim::verify(individual.robot, settings);
  return {rank, individual.id, individual.fitness, v.robust, v.worst_ratio, v.worst_condition};
}

std::optional<std::vector<FameVerdict>> verify_hall_of_fame(const evo::Evolution& run, const sim::Settings& settings) {
  std::vector<FameVerdict> verdicts;
  for (const evo::Individual* ind : run.top(kHallOfFame)) {
    verdicts.push_back(verify_fame(*ind, static_cast<int>(verdicts.size()) + 1, settings));
    if (core::interrupted()) return std::nullopt;
  }
  return verdicts;
}

std::string run_json(const evo::Evolution& run, const RunRecord& record) {
  const auto& state = run.state();
  const RunClock& clock = record.clock;
  const core::Machine machine = core::this_machine();
  nlohmann::json j;
  j["config"] = record.config_name;
  j["seed"] = state.seed;
  j["version"] = core::version();
  j["machine"] = {{"hostname", machine.hostname}, {"cpus", machine.cpus}, {"system", machine.system}};
  j["workers"] = clock.workers;
  j["robust_evaluations"] = state.config.robust_evaluations;
  j["verify_top"] = state.config.verify_top;
  j["started"] = clock.started;
  j["ended"] = clock.ended.empty() ? nlohmann::json(nullptr) : nlohmann::json(clock.ended);
  j["sessions"] = clock.sessions;
  j["wall_seconds"] = clock.wall_seconds;
  j["iterations"] = state.iteration;
  j["iterations_planned"] = state.config.iterations;
  j["finished"] = run.finished();
  j["evaluations"] = state.evaluations;
  j["evaluations_per_second"] = clock.wall_seconds > 0 ? static_cast<double>(state.evaluations) / clock.wall_seconds : 0.0;
  const evo::LogTotals totals = evo::totals(state.log);
  j["invalid_children"] = totals.invalid;
  j["failed_evaluations"] = totals.failed;
  j["verified_robots"] = totals.verified;
  j["fragile_robots"] = evo::count_fragile(state.failures);
  nlohmann::json b = nlohmann::json::object();
  for (const auto& base : record.baselines) b[base.name] = {{"fitness", base.fitness}, {"failure", base.failure}};
  j["baselines"] = b;
  if (!record.hall_of_fame.empty()) {
    nlohmann::json fame = nlohmann::json::array();
    for (const auto& f : record.hall_of_fame)
      fame.push_back({{"rank", f.rank},
                      {"id", f.id},
                      {"fitness", f.fitness},
                      {"file", fame_file(f.rank, f.id)},
                      {"verify",
                       {{"verdict", f.robust ? "robust" : "fragile"},
                        {"worst_ratio", f.worst_ratio},
                        {"worst_condition", f.worst_condition}}}});
    j["hall_of_fame"] = fame;
  }
  if (!state.bests.empty()) {
    const auto& best = state.bests.back();
    j["best"] = {{"id", best.id},
                 {"fitness", best.fitness},
                 {"iteration", best.iteration},
                 {"file", best_file(best.iteration, best.id)}};
  }
  return j.dump(2) + "\n";
}

core::Result<RunRecord> parse_run_json(const std::string& text, const std::string& file) {
  try {
    const auto j = nlohmann::json::parse(text);
    RunRecord r;
    r.config_name = j.at("config").get<std::string>();
    for (const auto& [name, b] : j.at("baselines").items())
      r.baselines.push_back({name, b.at("fitness").get<double>(), b.at("failure").get<std::string>()});
    if (j.contains("hall_of_fame"))
      for (const auto& f : j.at("hall_of_fame")) {
        const auto& v = f.at("verify");
        const std::string verdict = v.at("verdict").get<std::string>();
        if (verdict != "robust" && verdict != "fragile")
          return core::error_at(file, 0, 0, "cannot read the run's record: verdict '" + verdict +
                                                "' is neither robust nor fragile");
        r.hall_of_fame.push_back({f.at("rank").get<int>(), f.at("id").get<std::uint64_t>(),
                                  f.at("fitness").get<double>(), verdict == "robust",
                                  v.at("worst_ratio").get<double>(), v.at("worst_condition").get<std::string>()});
      }
    r.clock.started = j.at("started").get<std::string>();
    r.clock.sessions = j.at("sessions").get<int>();
    r.clock.ended = j.at("ended").is_string() ? j["ended"].get<std::string>() : "";
    r.clock.wall_seconds = j.at("wall_seconds").get<double>();
    r.clock.workers = j.at("workers").get<int>();
    r.version = j.value("version", std::string("unknown"));
    if (j.contains("machine")) {
      const auto& m = j["machine"];
      r.machine.hostname = m.value("hostname", std::string("unknown host"));
      r.machine.cpus = m.value("cpus", 0);
      r.machine.system = m.value("system", std::string());
    }
    return r;
  } catch (const std::exception& e) {
    return core::error_at(file, 0, 0, std::string("cannot read the run's record: ") + e.what());
  }
}

}  // namespace adam::runs
