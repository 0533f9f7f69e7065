#pragma once
// Physics settings of an episode: the [simulation] section of a run's config. The field
// table below is the single place that knows each setting's key, unit, range and
// meaning; the config reader, the config writer and validate() all use it.

#include <string>
#include <vector>

#include "core/diagnostic.h"

namespace adam::sim {

struct Settings {
  double seconds = 10.0;          ///< s, timed phase, in [0.1, 3600]
  double settle = 1.0;            ///< s, settling phase before it (motors hold the initial angle), in [0, 60]
  double dt = 0.005;              ///< s, fixed step, in [0.0005, 0.02]
  double gravity = 9.81;          ///< m/s^2, in [0, 100]
  double friction = 1.0;          ///< Coulomb coefficient with the ground, in [0, 10]
  double self_friction = 0.3;     ///< Coulomb coefficient between two parts of the robot, in [0, 10]
  double motor_stiffness = 15.0;   ///< alpha, N·m/rad, powered hinges, in [0, 100]
  double motor_damping = 0.24;    ///< beta, N·m·s/rad, powered hinges, in [0.001, 10]
  double torque_limit = 1.5;      ///< N·m, stall torque of powered hinges, in [0, 100]
  double speed_limit = 6.2;      ///< rad/s, no-load speed of powered hinges, in [0.1, 1000]
  double elastic_stiffness = 0.5; ///< k, N·m/rad, elastic hinges, in [0, 100]
  double elastic_damping = 0.005; ///< c, N·m·s/rad, elastic hinges, in [0, 10]
  double cube_size = 0.06;        ///< m, cube edge L, in [0.01, 1]
  double cube_mass = 0.15;        ///< kg per cube, in [0.01, 100]
  int solver_iterations = 20;     ///< QuickStep iterations, in [1, 1000]
  double contact_erp = 0.5;       ///< share of a contact's penetration removed per step, in [0, 1]
  double contact_cfm = 1e-5;      ///< m/(N·s), contact softness, 1/(dt k_p + k_d), in [0, 1]
  double contact_layer = 0.0001;  ///< m, penetration left uncorrected, in [0, 0.01]
  double stop_erp = 0.8;          ///< share of a hinge's overshoot past its stop removed per step, in [0, 1]
  double stop_cfm = 1e-4;         ///< rad/(N·m·s), softness of the hinge stops, in [0, 1]
};

/// One setting as the config file knows it.
struct SettingField {
  const char* key;
  const char* unit;
  const char* doc;
  double min;
  double max;
  bool integer;
  double Settings::*number;  ///< null for the integer field
  int Settings::*whole;      ///< null for the real fields
};

const std::vector<SettingField>& setting_fields();

double get(const Settings& s, const SettingField& f);
void set(Settings& s, const SettingField& f, double value);

/// Every setting outside its range, as "key: value V outside [min, max]".
core::Diagnostics validate(const Settings& settings, const std::string& file = "");

}  // namespace adam::sim
