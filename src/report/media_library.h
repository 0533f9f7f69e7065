#pragma once
// What the commands need of the media pipeline and of the report, as one table of
// functions in libadam_media.so. That library holds render, video, media and report, and
// brings OSMesa (with LLVM), OpenCV (with FFmpeg, GStreamer, ...) and libpng, so adam
// opens it only when a command draws, films or writes a report (app/plugins.h). The table
// lives here, at the top of the library's subsystems, and the library's entry point beside it.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/interrupt.h"
#include "core/result.h"
#include "media/movie.h"
#include "media/race.h"
#include "media/views.h"
#include "render/camera.h"
#include "render/shaders.h"
#include "report/builder.h"
#include "report/dossier.h"
#include "report/summary_builder.h"
#include "robot/robot.h"
#include "sim/trajectory.h"

namespace adam::report {

inline constexpr char kMediaPluginFile[] = "libadam_media.so";
inline constexpr char kMediaPluginEntry[] = "adam_media_plugin";

/// A picture of a robot at rest, as `adam render` draws it.
struct PictureRequest {
  int width = 640;   ///< px
  int height = 480;  ///< px
  render::CameraMode camera = render::CameraMode::chase;
  const render::ShaderSources* shaders = nullptr;  ///< nullptr: the built-in shaders
  std::vector<std::string> labels;                 ///< a text per module drawn next to it; empty: none
};

struct MediaPlugin {
  std::size_t size = sizeof(MediaPlugin);  ///< bytes; a library of another build may differ
  const char* version = nullptr;           ///< core::version() of the library
  /// core::use_interrupt_state: the library's copy of core then sees the caller's Ctrl-C and
  /// registers its temp files where the caller's signal handler removes them.
  void (*use_interrupt_state)(core::InterruptState* host) = nullptr;
  /// media::load_shaders: the files of `dir`, or the built-in set when it is empty.
  core::Result<render::ShaderSources> (*load_shaders)(const std::string& dir) = nullptr;
  /// media::stills_every
  std::vector<double> (*stills_every)(double every, double duration) = nullptr;
  /// media::write_movie
  core::Result<media::Movie> (*write_movie)(const robot::Robot& robot, const sim::Trajectory& trajectory,
                                            const std::string& path, const media::MovieOptions& options) = nullptr;
  /// media::write_views
  core::Result<media::Views> (*write_views)(const robot::Robot& robot, const sim::Trajectory& trajectory,
                                            const std::vector<media::View>& views, const std::string& composite,
                                            const media::MovieOptions& options) = nullptr;
  /// media::write_race
  core::Result<media::Movie> (*write_race)(const std::vector<media::RaceEntry>& entries, const std::string& path,
                                           const media::MovieOptions& options) = nullptr;
  /// The PNG bytes of `robot` at rest.
  core::Result<std::string> (*picture_png)(const robot::Robot& robot, const PictureRequest& request) = nullptr;
  /// make_report
  core::Result<MadeReport> (*make_report)(const std::string& run_dir, const ReportOptions& options) = nullptr;
  /// make_dossier
  core::Result<MadeDossier> (*make_dossier)(const DossierRobot& robot, const std::string& dir) = nullptr;
  /// make_run_dossier
  core::Result<MadeDossier> (*make_run_dossier)(const std::string& run_dir, std::optional<std::uint64_t> id,
                                                        const std::string& dir) = nullptr;
  /// make_summary
  core::Result<MadeSummary> (*make_summary)(const runs::SummaryRuns& runs, const std::string& dir) = nullptr;
};

}  // namespace adam::report

/// The library's table, valid while the library stays open.
extern "C" const adam::report::MediaPlugin* adam_media_plugin();
