#include "report/dossier.h"

#include <filesystem>
#include <system_error>

#include "core/machine.h"
#include "core/version.h"
#include "media/views.h"
#include "report/gait_diagram.h"
#include "report/joint_traces.h"
#include "report/replay.h"
#include "report/stage.h"
#include "report/templates.h"
#include "runs/trajectory_csv.h"
#include "runs/saved_robots.h"
#include "sim/episode.h"
#include "sim/gait.h"

namespace adam::report {

namespace {

namespace fs = std::filesystem;

// frames per second of the recording: 50 divides the physics rate of the default step
// (0.005 s), and resolves footfalls to 20 ms; the movies resample it to their own rate
constexpr double kRecordFps = 50.0;
// px, each camera's movie and their composite: drawing three cameras and encoding four
// H.264 streams is most of a dossier's time, hence less than the report's 640x480
constexpr int kMovieWidth = 480;
constexpr int kMovieHeight = 360;
// the movies' rate: half the recording's, so that each movie frame is a recorded one
constexpr double kMovieFps = kRecordFps / 2;

std::uintmax_t folder_bytes(const std::string& dir) {
  std::uintmax_t bytes = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.is_regular_file(ec))
      if (const auto size = e.file_size(ec); !ec) bytes += size;
  return bytes;
}

DossierVerdict measured_verdict(const robot::Robot& robot, const sim::Settings& settings,
                                const std::vector<std::string>& paths) {
  const sim::Verification v = sim::verify(robot, settings, &paths);
  DossierVerdict d;
  d.robust = v.robust;
  d.worst_ratio = v.worst_ratio;
  d.worst_condition = v.worst_condition;
  d.origin = "measured for this dossier";
  d.conditions = v.conditions;
  return d;
}

// the three cameras' movies and their composite
core::Result<bool> film(const DossierRobot& r, const sim::Trajectory& trajectory, const ReportStage& stage,
                        DossierPage& page, core::Diagnostics& notes) {
  const std::vector<std::pair<render::CameraMode, std::string>> cameras = {
      {render::CameraMode::chase, "chase camera"}, {render::CameraMode::side, "side camera"},
      {render::CameraMode::top, "top camera"}};
  std::vector<media::View> views;
  for (const auto& [mode, label] : cameras) {
    auto path = stage.path(std::string(render::camera_mode_name(mode)) + ".mp4");
    if (!path) return path.diagnostics();
    views.push_back({mode, *path});
  }
  auto composite = stage.path("views.mp4");
  if (!composite) return composite.diagnostics();
  media::MovieOptions options;
  options.width = kMovieWidth;
  options.height = kMovieHeight;
  options.fps = kMovieFps;
  auto made = media::write_views(r.robot, trajectory, views, *composite, options);
  if (!made) return made.diagnostics();
  const auto name = [](const std::string& path) { return fs::path(path).filename().string(); };
  for (const auto* m : {&made->composite, &made->movies[0], &made->movies[1], &made->movies[2]})
    notes.insert(notes.end(), m->notes.begin(), m->notes.end());
  page.views = DossierMovie{name(made->composite.path), "the three cameras", kMovieWidth, kMovieHeight};
  for (std::size_t i = 0; i < cameras.size(); ++i)
    page.movies.push_back({name(made->movies[i].path), cameras[i].second, kMovieWidth, kMovieHeight});
  return true;
}

}  // namespace

sim::EpisodeResult record_episode(const DossierRobot& r, sim::Trajectory& trajectory) {
  const sim::Recording recording{kRecordFps};
  const std::vector<std::string> paths = r.paths.empty() ? robot::default_names(r.robot) : r.paths;
  return sim::simulate(r.robot, r.settings, sim::Condition{}, &recording, &trajectory, &paths);
}

core::Result<MadeDossier> make_dossier(const DossierRobot& r, const std::string& dir) {
  auto stage = ReportStage::open_folder(dir);
  if (!stage) return stage.diagnostics();
  MadeDossier made;

  DossierPage page;
  page.name = r.robot.name;
  page.source = r.source;
  page.generator = std::string("adam ") + core::version();
  page.generated = core::utc_now();
  page.settings = r.settings;
  page.robot = &r.robot;
  page.paths = r.paths.empty() ? robot::default_names(r.robot) : r.paths;
  page.lineage = r.lineage;

  sim::Trajectory trajectory;
  page.episode = record_episode(r, trajectory);
  page.gait = sim::gait_stats(trajectory);
  page.mass = trajectory.total_mass;
  page.verdict = r.verdict ? *r.verdict : measured_verdict(r.robot, r.settings, page.paths);

  if (auto filmed = film(r, trajectory, *stage, page, made.notes); !filmed) return filmed.diagnostics();
  if (auto replay = write_replay(stage->folder(), r.robot, trajectory); !replay) return replay.diagnostics();
  page.replay = "replay.html";
  page.gait_svg = "gait.svg";
  if (auto w = stage->write(page.gait_svg, gait_diagram_svg(trajectory, page.gait)); !w) return w.diagnostics();
  if (!trajectory.hinge_modules.empty()) {
    page.joints_svg = "joints.svg";
    if (auto w = stage->write(page.joints_svg, joint_traces_svg(trajectory)); !w) return w.diagnostics();
  }
  page.script = r.script.empty() ? runs::robot_script(r.robot, r.robot.name, {}) : r.script;
  page.script_file = "robot.adam";
  if (auto w = stage->write(page.script_file, page.script); !w) return w.diagnostics();
  if (auto w = stage->write("trajectory.csv", runs::trajectory_csv(trajectory)); !w) return w.diagnostics();
  page.downloads = {{"robot.adam", "the script (robot.adam)"},
                    {"trajectory.csv", "the recorded episode (trajectory.csv, columns in docs/trajectory.md)"},
                    {page.views->src, "the composite movie (" + page.views->src + ")"}};
  if (auto w = stage->write("style.css", std::string(template_text("style.css"))); !w) return w.diagnostics();
  if (auto w = stage->write("index.html", render_dossier_page(template_text("dossier.html"), page)); !w)
    return w.diagnostics();
  made.distance = page.episode.distance;
  made.bytes = folder_bytes(stage->folder());
  auto index = stage->commit();
  if (!index) return index.diagnostics();
  made.index = *index;
  return made;
}

}  // namespace adam::report
