#include "report/fame_films.h"

#include <algorithm>
#include <filesystem>

#include "core/interrupt.h"
#include "media/race.h"
#include "report/dossier_subject.h"
#include "report/dossier_workers.h"

namespace adam::report {

namespace {

constexpr double kRaceFps = 30.0;

// each job's dossier, in worker processes when they can be had (counted in `workers`),
// else here one by one
std::vector<core::Result<MadeDossier>> make_dossiers(const runs::RunFolder& folder, const std::vector<DossierJob>& jobs,
                                                     int& workers) {
  if (auto pool = DossierWorkers::start(folder)) {
    workers = pool->workers();
    return pool->make(jobs);
  }
  std::vector<core::Result<MadeDossier>> made;
  for (const DossierJob& job : jobs) {
    if (core::interrupted()) {
      made.emplace_back(core::error_at(folder.dir, 0, 0, "interrupted while filming the hall of fame"));
      continue;
    }
    auto robot = run_robot(folder, job.id);
    made.emplace_back(robot ? make_dossier(*robot, job.dir) : core::Result<MadeDossier>(robot.diagnostics()));
    if (!made.back()) break;  // the report fails with it
  }
  return made;
}

}  // namespace

core::Result<FameFilms> film_fame(const runs::RunFolder& folder, const std::vector<const evo::Individual*>& fame,
                                  const ReportStage& stage, std::size_t raced) {
  FameFilms films;
  std::vector<DossierJob> jobs;
  for (const evo::Individual* member : fame) {
    const std::string relative = "dossiers/" + std::to_string(member->id);
    jobs.push_back({member->id, (std::filesystem::path(stage.folder()) / relative).string()});
    films.dossiers.push_back(relative + "/index.html");
  }
  for (auto& made : make_dossiers(folder, jobs, films.workers)) {
    if (!made) return made.diagnostics();
    films.notes.insert(films.notes.end(), made->notes.begin(), made->notes.end());
  }

  // the race replays the episodes the dossiers recorded (the movie resamples them to its
  // own rate); they are recorded again here, which costs little beside the drawing
  std::vector<media::RaceEntry> entries;
  for (std::size_t k = 0; k < std::min(raced, fame.size()); ++k) {
    auto robot = run_robot(folder, fame[k]->id);
    if (!robot) return robot.diagnostics();
    sim::Trajectory trajectory;
    record_episode(*robot, trajectory);
    entries.push_back({robot->robot, std::move(trajectory), "robot " + std::to_string(fame[k]->id)});
  }
  if (entries.empty()) return films;
  auto path = stage.path("race.mp4");
  if (!path) return path.diagnostics();
  media::MovieOptions options;
  options.fps = kRaceFps;
  auto race = media::write_race(entries, *path, options);
  if (!race) return race.diagnostics();
  films.race = std::filesystem::path(race->path).filename().string();
  films.notes.insert(films.notes.end(), race->notes.begin(), race->notes.end());
  return films;
}

}  // namespace adam::report
