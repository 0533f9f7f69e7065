#include "interop/mjcf.h"

#include <algorithm>
#include <cmath>

#include "interop/detail/xml_writer.h"
#include "interop/servo.h"

namespace adam::interop {

using detail::number;
using detail::numbers;

namespace {

// room for contacts and constraint rows: a box on the plane touches it at up to 4 points,
// and each contact of a three-dimensional pyramidal cone takes 4 rows, one more row per
// hinge at its stop. MuJoCo 2.2 allocates memory quadratic in the rows, so room for
// every cube lying flat on the ground (and a few more) up to a cap; beyond it MuJoCo
// warns that its contact buffer is full and drops the excess.
constexpr int kContactsPerCube = 4;
constexpr int kSpareContacts = 20;
constexpr int kMinContacts = 100;  // MuJoCo's defaults
constexpr int kMinRows = 500;
constexpr int kMaxContacts = 500;
constexpr int kMaxRows = 2000;
constexpr int kRowsPerContact = 4;

// MuJoCo's contacts are springs with a time constant (solref), which its step must
// resolve; its default, 0.02 s, is a floor that gives way by millimetres under an
// impact, where Adam's is hard. Gaits that push off on a few contacts at the torque limit
// went 0.04-0.19 of their distance at Adam's step and MuJoCo's default floor, and 0.9 of
// it on a floor of 2 ms resolved by a step of a quarter of that (docs/export.md, the
// convergence study). So the file has that floor and a step that divides Adam's.
constexpr double kContactTimeConstant = 0.002;  // s
constexpr double kStepsPerTimeConstant = 4;

std::string quaternion(const core::Mat3& rotation) {
  const Eigen::Quaterniond q(rotation);
  return number(q.w()) + " " + number(q.x()) + " " + number(q.y()) + " " + number(q.z());
}

// the inertia tensor as principal moments and the rotation to their axes, exactly
// enough that MuJoCo rebuilds the tensor to rounding (its own diagonalisation of a
// fullinertia is only good to about 1e-7)
detail::Attributes principal_inertia(const core::Mat3& inertia) {
  const Eigen::SelfAdjointEigenSolver<core::Mat3> eig(inertia);
  core::Mat3 axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  return {{"diaginertia", numbers(eig.eigenvalues())}, {"quat", quaternion(axes)}};
}

void write_custom(detail::XmlWriter& w, const BodyTree& tree) {
  const sim::Settings& s = tree.settings;
  const ServoActuator servo = servo_actuator(s);
  w.open("custom");
  w.leaf("numeric", {{"name", "phases"}, {"size", "2"}, {"data", number(s.settle) + " " + number(s.seconds)}});
  w.leaf("numeric", {{"name", "servo"},
                     {"size", "4"},
                     {"data", number(servo.kp) + " " + number(servo.kv) + " " + number(servo.force_limit) + " " +
                                  number(servo.speed_limit)}});
  for (std::size_t j = 0; j < tree.rigid.hinges.size(); ++j) {
    const sim::HingeControl& c = tree.controls[j];
    if (c.kind != robot::Kind::powered) continue;
    const std::string& path = tree.paths[static_cast<std::size_t>(tree.rigid.hinges[j].module)];
    w.leaf("numeric", {{"name", "oscillator/" + path},
                       {"size", "4"},
                       {"data", number(c.amplitude) + " " + number(c.frequency) + " " + number(c.phase) + " " +
                                    number(c.rest)}});
  }
  w.close();
}

void write_joint(detail::XmlWriter& w, const BodyTree& tree, const TreeBody& b) {
  const sim::RigidHinge& h = tree.rigid.hinges[static_cast<std::size_t>(b.hinge)];
  const sim::HingeControl& c = tree.controls[static_cast<std::size_t>(b.hinge)];
  const sim::RigidBody& body = tree.rigid.bodies[static_cast<std::size_t>(b.body)];
  detail::Attributes a = {{"name", tree.paths[static_cast<std::size_t>(h.module)]},
                          {"pos", numbers(h.anchor - body.centre)},
                          {"axis", numbers(joint_axis(tree, b))},
                          {"ref", number(c.rest)}};
  if (c.kind == robot::Kind::elastic) {
    a.emplace_back("stiffness", number(tree.settings.elastic_stiffness));
    a.emplace_back("springref", number(c.rest));
    a.emplace_back("damping", number(tree.settings.elastic_damping));
  }
  w.leaf("joint", a);
}

void write_body_content(detail::XmlWriter& w, const BodyTree& tree, const TreeBody& b) {
  const sim::RigidBody& body = tree.rigid.bodies[static_cast<std::size_t>(b.body)];
  if (b.parent < 0) w.leaf("freejoint", {{"name", b.name}});
  else write_joint(w, tree, b);
  detail::Attributes inertial = {{"pos", "0 0 0"}, {"mass", number(body.mass)}};
  for (auto& a : principal_inertia(body.inertia)) inertial.push_back(std::move(a));
  w.leaf("inertial", inertial);
  for (int c : body.cubes) {
    const core::Pose& off = tree.rigid.cube_offset[static_cast<std::size_t>(c)];
    w.leaf("geom", {{"name", tree.cube_names[static_cast<std::size_t>(c)]},
                    {"pos", numbers(off.position)},
                    {"quat", quaternion(off.rotation)}});
  }
}

const core::Vec3& centre(const BodyTree& tree, const TreeBody& b) {
  return tree.rigid.bodies[static_cast<std::size_t>(b.body)].centre;
}

void write_bodies(detail::XmlWriter& w, const BodyTree& tree) {
  // the order is depth-first: close bodies until the innermost open one is the parent
  std::vector<int> open;
  for (std::size_t i = 0; i < tree.order.size(); ++i) {
    const TreeBody& b = tree.order[i];
    while (!open.empty() && open.back() != b.parent) {
      w.close();
      open.pop_back();
    }
    // a body's frame is its centre with the world's axes, placed relative to its parent's
    core::Vec3 pos = centre(tree, b);
    if (b.parent >= 0) pos -= centre(tree, tree.order[static_cast<std::size_t>(b.parent)]);
    w.open("body", {{"name", b.name}, {"pos", numbers(pos)}});
    write_body_content(w, tree, b);
    open.push_back(static_cast<int>(i));
  }
  for (; !open.empty(); open.pop_back()) w.close();
}

void write_actuators(detail::XmlWriter& w, const BodyTree& tree) {
  const ServoActuator servo = servo_actuator(tree.settings);
  bool any = false;
  for (std::size_t j = 0; j < tree.rigid.hinges.size(); ++j) {
    if (tree.controls[j].kind != robot::Kind::powered) continue;
    if (!any) w.open("actuator");
    any = true;
    const std::string& path = tree.paths[static_cast<std::size_t>(tree.rigid.hinges[j].module)];
    w.leaf("general", {{"name", path},
                       {"joint", path},
                       {"gaintype", "fixed"},
                       {"gainprm", number(servo.kp)},
                       {"biastype", "affine"},
                       {"biasprm", "0 " + number(-servo.kp) + " " + number(-servo.kv)},
                       {"forcelimited", "true"},
                       {"forcerange", number(-servo.force_limit) + " " + number(servo.force_limit)}});
  }
  if (any) w.close();
}

}  // namespace

double mujoco_step(double dt) {
  const double longest = kContactTimeConstant / kStepsPerTimeConstant;
  return dt / std::ceil(dt / longest - 1e-9);
}

std::string write_mjcf(const BodyTree& tree) {
  const sim::Settings& s = tree.settings;
  // cubes touch each other with self_friction; the ground's priority makes a cube on the
  // ground take the ground's friction instead of MuJoCo's larger of the two
  const std::string friction = number(s.friction) + " 0 0";
  const std::string self_friction = number(s.self_friction) + " 0 0";
  const int ncube = static_cast<int>(tree.rigid.cube_body.size());
  const int ncontact = std::clamp(kContactsPerCube * ncube + kSpareContacts, kMinContacts, kMaxContacts);
  const int nrow =
      std::clamp(kRowsPerContact * ncontact + static_cast<int>(tree.rigid.hinges.size()), kMinRows, kMaxRows);

  detail::XmlWriter w;
  w.comment("robot '" + tree.robot + "' exported by adam at its start pose; see docs/export.md");
  w.open("mujoco", {{"model", tree.robot}});
  w.leaf("compiler", {{"angle", "radian"}, {"inertiafromgeom", "false"}});
  w.leaf("option", {{"timestep", number(mujoco_step(s.dt))}, {"gravity", "0 0 " + number(-s.gravity)}, {"integrator", "implicit"}});
  w.leaf("size", {{"nconmax", std::to_string(ncontact)}, {"njmax", std::to_string(nrow)}});
  write_custom(w, tree);
  w.open("default");
  const std::string half = number(s.cube_size / 2);
  w.leaf("geom", {{"type", "box"}, {"size", half + " " + half + " " + half}, {"condim", "3"}, {"friction", self_friction},
                  {"solref", number(kContactTimeConstant) + " 1"}});
  w.leaf("joint", {{"type", "hinge"}, {"limited", "true"}, {"range", number(-core::kPi / 2) + " " + number(core::kPi / 2)}});
  w.close();
  w.open("worldbody");
  w.leaf("geom", {{"name", "ground"}, {"type", "plane"}, {"size", "0 0 1"}, {"friction", friction}, {"priority", "1"}});
  write_bodies(w, tree);
  w.close();
  write_actuators(w, tree);
  w.close();
  return w.text();
}

}  // namespace adam::interop
