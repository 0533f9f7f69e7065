#include "runs/verification_json.h"

#include <nlohmann/json.hpp>

namespace adam::runs {

std::string verification_json(const std::string& name, const sim::Verification& v) {
  nlohmann::json conditions = nlohmann::json::array();
  for (const auto& c : v.conditions)
    conditions.push_back({{"condition", c.name},
                          {"distance", c.distance},
                          {"ratio", c.ratio},
                          {"agrees", c.agrees},
                          {"stop", sim::stop_name(c.stop)},
                          {"stopped_reason", c.stop == sim::Stop::completed ? "completed" : c.reason}});
  const nlohmann::json j = {{"robot", name},
                            {"nominal", v.nominal},
                            {"nominal_stop", sim::stop_name(v.nominal_stop)},
                            {"verdict", sim::verdict_name(v)},
                            {"worst_ratio", v.worst_ratio},
                            {"worst_condition", v.worst_condition},
                            {"broken_by", v.robust ? nlohmann::json(nullptr) : nlohmann::json(v.broken_by)},
                            {"conditions", conditions}};
  return j.dump(2);
}

}  // namespace adam::runs
