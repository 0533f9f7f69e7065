#include "report/fame_films.h"

#include <filesystem>

#include "core/interrupt.h"
#include "core/numbers.h"
#include "media/race.h"
#include "report/dossier_subject.h"

namespace adam::report {

namespace {

constexpr double kRaceFps = 30.0;

}  // namespace

core::Result<FameFilms> film_fame(const runs::RunFolder& folder, const std::vector<const evo::Individual*>& fame,
                                  const ReportStage& stage) {
  FameFilms films;
  std::vector<media::RaceEntry> entries;
  for (const evo::Individual* member : fame) {
    if (core::interrupted()) return core::error_at(folder.dir, 0, 0, "interrupted while filming the hall of fame");
    auto robot = run_robot(folder, member->id);
    if (!robot) return robot.diagnostics();
    const std::string relative = "dossiers/" + std::to_string(member->id);
    auto made = make_dossier(*robot, (std::filesystem::path(stage.folder()) / relative).string());
    if (!made) return made.diagnostics();
    films.notes.insert(films.notes.end(), made->notes.begin(), made->notes.end());
    films.dossiers.push_back(relative + "/index.html");

    // the race replays the dossier's episode (the movie resamples it to its own rate)
    entries.push_back({member->robot, std::move(made->trajectory), "robot " + std::to_string(member->id)});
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
