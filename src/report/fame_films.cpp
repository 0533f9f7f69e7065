#include "report/fame_films.h"

#include <algorithm>
#include <filesystem>

#include "core/interrupt.h"
#include "media/race.h"
#include "report/dossier_subject.h"

namespace adam::report {

namespace {

constexpr double kRaceFps = 30.0;

}  // namespace

FameFilming::FameFilming(const runs::RunFolder& folder, std::vector<const evo::Individual*> fame,
                         const ReportStage& stage)
    : m_folder(folder), m_fame(std::move(fame)), m_stage(stage) {}

core::Result<std::unique_ptr<FameFilming>> FameFilming::start(const runs::RunFolder& folder,
                                                              const std::vector<const evo::Individual*>& fame,
                                                              const ReportStage& stage) {
  std::unique_ptr<FameFilming> f(new FameFilming(folder, fame, stage));
  std::vector<DossierJob> jobs;
  for (const evo::Individual* member : fame) {
    const std::string relative = "dossiers/" + std::to_string(member->id);
    jobs.push_back({member->id, (std::filesystem::path(stage.folder()) / relative).string()});
    f->m_dossiers.push_back(relative + "/index.html");
  }
  f->m_workers = DossierWorkers::start(folder);
  if (f->m_workers) {
    // the pool's thread only waits on the workers' pipes, and never forks (no lost
    // worker is replaced): safe beside this process's drawing
    DossierWorkers& workers = *f->m_workers;
    std::atomic<bool>& cancel = f->m_cancel;
    f->m_making = std::async(std::launch::async, [&workers, &cancel, jobs] {
      return workers.make(jobs, [&cancel] { return cancel.load() || core::interrupted(); });
    });
    return f;
  }
  for (const DossierJob& job : jobs) {
    if (core::interrupted()) {
      f->m_made.emplace_back(core::error_at(folder.dir, 0, 0, "interrupted while filming the hall of fame"));
      break;
    }
    auto robot = run_robot(folder, job.id);
    f->m_made.emplace_back(robot ? make_dossier(*robot, job.dir) : core::Result<MadeDossier>(robot.diagnostics()));
    if (!f->m_made.back()) break;  // the report fails with it
  }
  return f;
}

FameFilming::~FameFilming() {
  m_cancel = true;
  if (m_making.valid()) m_making.wait();
}

core::Result<std::string> FameFilming::race(std::size_t raced, core::Diagnostics& notes) {
  // the race replays the episodes the dossiers record (the movie resamples them to its
  // own rate); they are recorded again here, which costs little beside the drawing
  std::vector<media::RaceEntry> entries;
  for (std::size_t k = 0; k < std::min(raced, m_fame.size()); ++k) {
    auto robot = run_robot(m_folder, m_fame[k]->id);
    if (!robot) return robot.diagnostics();
    sim::Trajectory trajectory;
    record_episode(*robot, trajectory);
    entries.push_back({robot->robot, std::move(trajectory), "robot " + std::to_string(m_fame[k]->id)});
  }
  if (entries.empty()) return std::string();
  auto path = m_stage.path("race.mp4");
  if (!path) return path.diagnostics();
  media::MovieOptions options;
  options.fps = kRaceFps;
  auto race = media::write_race(entries, *path, options);
  if (!race) return race.diagnostics();
  notes.insert(notes.end(), race->notes.begin(), race->notes.end());
  return std::filesystem::path(race->path).filename().string();
}

core::Result<int> FameFilming::finish(core::Diagnostics& notes) {
  if (m_making.valid()) m_made = m_making.get();
  for (auto& made : m_made) {
    if (!made) return made.diagnostics();
    notes.insert(notes.end(), made->notes.begin(), made->notes.end());
  }
  return m_workers ? m_workers->workers() : 0;
}

}  // namespace adam::report
