#include "runs/episode_json.h"

#include <nlohmann/json.hpp>

namespace adam::runs {

namespace {
nlohmann::json vec(const core::Vec3& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

std::string episode_json(const std::string& name, const sim::EpisodeResult& r, const sim::Settings& s) {
  const nlohmann::json j = {{"robot", name},
                            {"distance", r.distance},
                            {"fitness", r.fitness},
                            {"seconds", r.seconds},
                            {"settle", s.settle},
                            {"start_com", vec(r.start_com)},
                            {"final_com", vec(r.final_com)},
                            {"path_length", r.path_length},
                            {"mean_speed", r.mean_speed},
                            {"max_height", r.max_height},
                            {"steps", r.steps},
                            {"stop", sim::stop_name(r.stop)},
                            {"stopped_reason", r.stop == sim::Stop::completed ? "completed" : r.reason},
                            {"engine_messages", r.engine_messages}};
  return j.dump(2);
}

}  // namespace adam::runs
