#include "sim/settings.h"

#include <cmath>

#include "core/numbers.h"

namespace adam::sim {

const std::vector<SettingField>& setting_fields() {
  static const std::vector<SettingField> kFields = {
      {"seconds", "s", "length of the timed phase; fitness is the distance covered in it", 0.1, 3600, false,
       &Settings::seconds, nullptr},
      {"settle", "s", "settling phase before the timed phase; motors hold the initial angles", 0, 60, false,
       &Settings::settle, nullptr},
      {"dt", "s", "fixed physics step", 0.0005, 0.02, false, &Settings::dt, nullptr},
      {"gravity", "m/s^2", "gravitational acceleration", 0, 100, false, &Settings::gravity, nullptr},
      {"friction", "", "Coulomb friction coefficient between the robot and the ground", 0, 10, false,
       &Settings::friction, nullptr},
      {"self_friction", "", "Coulomb friction coefficient between two parts of the robot", 0, 10, false,
       &Settings::self_friction, nullptr},
      {"motor_stiffness", "N*m/rad", "alpha of the PD controller of powered hinges", 0, 100, false,
       &Settings::motor_stiffness, nullptr},
      {"motor_damping", "N*m*s/rad", "beta of the PD controller of powered hinges", 0.001, 10, false,
       &Settings::motor_damping, nullptr},
      {"torque_limit", "N*m", "stall torque of powered hinges: the most the servo gives, at rest", 0, 100, false,
       &Settings::torque_limit, nullptr},
      {"speed_limit", "rad/s", "no-load speed of powered hinges: the servo's torque falls to 0 there", 0.1, 1000,
       false, &Settings::speed_limit, nullptr},
      {"elastic_stiffness", "N*m/rad", "spring constant of elastic hinges", 0, 100, false,
       &Settings::elastic_stiffness, nullptr},
      {"elastic_damping", "N*m*s/rad", "damping of elastic hinges", 0, 10, false, &Settings::elastic_damping,
       nullptr},
      {"cube_size", "m", "edge of a cube (a module is two cubes)", 0.01, 1, false, &Settings::cube_size, nullptr},
      {"cube_mass", "kg", "mass of one cube", 0.01, 100, false, &Settings::cube_mass, nullptr},
      {"solver_iterations", "", "iterations of ODE's QuickStep solver per step", 1, 1000, true, nullptr,
       &Settings::solver_iterations},
      {"contact_erp", "", "share of a contact's penetration removed per step", 0, 1, false, &Settings::contact_erp,
       nullptr},
      {"contact_cfm", "m/(N*s)", "constraint force mixing of contacts: their softness", 0, 1, false, &Settings::contact_cfm,
       nullptr},
      {"contact_layer", "m", "penetration left uncorrected, so resting contacts persist", 0, 0.01, false,
       &Settings::contact_layer, nullptr},
      {"stop_erp", "", "share of a hinge's overshoot past its stop removed per step", 0, 1, false,
       &Settings::stop_erp, nullptr},
      {"stop_cfm", "rad/(N*m*s)", "constraint force mixing of the hinge stops: their softness", 0, 1, false, &Settings::stop_cfm,
       nullptr},
  };
  return kFields;
}

double get(const Settings& s, const SettingField& f) {
  return f.integer ? static_cast<double>(s.*(f.whole)) : s.*(f.number);
}

void set(Settings& s, const SettingField& f, double value) {
  if (f.integer) s.*(f.whole) = static_cast<int>(value);
  else s.*(f.number) = value;
}

core::Diagnostics validate(const Settings& settings, const std::string& file) {
  core::Diagnostics out;
  for (const auto& f : setting_fields()) {
    const double v = get(settings, f);
    if (!(std::isfinite(v) && v >= f.min && v <= f.max))
      out.push_back(core::error_at(file, 0, 0,
                                   std::string("simulation.") + f.key + ": value " + core::format_double(v) +
                                       " outside [" + core::format_double(f.min) + ", " +
                                       core::format_double(f.max) + "]"));
  }
  return out;
}

}  // namespace adam::sim
