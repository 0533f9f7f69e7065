#include "report/dossier_subject.h"

#include <algorithm>
#include <string>

#include "core/numbers.h"
#include "runs/run_files.h"
#include "runs/saved_robots.h"

namespace adam::report {

namespace {

DossierLineage lineage_of(const evo::Individual& ind, int rank) {
  DossierLineage l;
  l.id = ind.id;
  if (!ind.parents.empty()) l.mother = ind.parents.front();
  l.made_by = std::string(evo::operator_name(ind.op));
  l.born = ind.born;
  l.run_fitness = ind.fitness;
  l.rank = rank;
  return l;
}

}  // namespace

core::Result<DossierRobot> run_robot(const runs::RunFolder& f, std::optional<std::uint64_t> id) {
  const evo::Evolution& run = *f.run;
  const std::uint64_t wanted = id.value_or(run.best().id);
  DossierRobot r;
  r.settings = f.config.simulation;
  const auto fame = run.top(runs::kHallOfFame);
  const auto in_population = std::find_if(run.population().begin(), run.population().end(),
                                          [&](const evo::Individual& i) { return i.id == wanted; });
  if (in_population != run.population().end()) {
    int rank = 0;
    for (std::size_t k = 0; k < fame.size(); ++k)
      if (fame[k]->id == wanted) rank = static_cast<int>(k) + 1;
    r.robot = in_population->robot;
    // named as the run's files name it: hall_of_fame/ holds fame_ID
    r.robot.name = (rank > 0 ? "fame_" : "robot_") + std::to_string(wanted);
    r.lineage = lineage_of(*in_population, rank);
  } else {
    const auto found = std::find_if(run.bests().begin(), run.bests().end(),
                                    [&](const evo::NewBest& b) { return b.id == wanted; });
    if (found == run.bests().end()) {
      std::string ids;
      for (const evo::Individual* i : fame) ids += (ids.empty() ? "" : ", ") + std::to_string(i->id);
      return core::error_at(f.dir, 0, 0, "the run holds no robot " + std::to_string(wanted) +
                                             " (it keeps its last population and its new bests; the hall of fame is " +
                                             ids + ")");
    }
    r.robot = found->robot;
    r.robot.name = "best_" + std::to_string(wanted);  // as the report's robots/best_ID.adam
    // a new best that left the population: what the ancestry still knows of it
    DossierLineage l;
    l.id = found->id;
    l.run_fitness = found->fitness;
    l.born = found->iteration;
    l.made_by = "unknown (no longer in the population)";
    for (const evo::Record& rec : run.ancestry(found->id))
      if (rec.id == found->id) {
        if (!rec.parents.empty()) l.mother = rec.parents.front();
        l.made_by = std::string(evo::operator_name(rec.op));
        l.born = rec.born;
      }
    r.lineage = l;
  }
  for (const runs::FameVerdict& v : f.record.hall_of_fame)
    if (v.id == wanted) r.verdict = DossierVerdict{v.robust, v.worst_ratio, v.worst_condition, "recorded by the run", {}};
  r.script = runs::robot_script(r.robot, r.robot.name, {"robot " + std::to_string(wanted) + " of run " + f.dir});
  r.source = "Robot " + std::to_string(wanted) + " of run " + f.dir + " (fitness in the run " +
             core::format_fixed(r.lineage->run_fitness, 3) + " m)";
  return r;
}


core::Result<MadeDossier> make_run_dossier(const std::string& run_dir, std::optional<std::uint64_t> id,
                                           const std::string& dir) {
  auto folder = runs::read_run_folder(run_dir, runs::Need::population);
  if (!folder) return folder.diagnostics();
  auto robot = run_robot(*folder, id);
  if (!robot) return robot.diagnostics();
  const std::string into = dir.empty() ? run_dir + "/dossiers/" + std::to_string(robot->lineage->id) : dir;
  return make_dossier(*robot, into);
}

}  // namespace adam::report
