#include "interop/urdf.h"

#include "interop/detail/xml_writer.h"
#include "interop/servo.h"

namespace adam::interop {

using core::Mat3;
using core::Pose;
using core::Vec3;
using detail::number;
using detail::numbers;

namespace {

Pose inverse(const Pose& p) { return {p.rotation.transpose(), -(p.rotation.transpose() * p.position)}; }

// roll pitch yaw about the fixed x, y and z axes: R = Rz(yaw) Ry(pitch) Rx(roll)
std::string rpy(const Mat3& r) {
  const Vec3 ypr = r.eulerAngles(2, 1, 0);
  return number(ypr.z()) + " " + number(ypr.y()) + " " + number(ypr.x());
}

detail::Attributes origin(const Pose& p) { return {{"xyz", numbers(p.position)}, {"rpy", rpy(p.rotation)}}; }

// a link's frame at the start pose: the root's at its centre with the world's axes; a
// child's on its hinge's axis, turning with it (the frame of the hinge's cube it holds)
Pose link_frame(const BodyTree& tree, const TreeBody& b) {
  const sim::RigidBody& body = tree.rigid.bodies[static_cast<std::size_t>(b.body)];
  if (b.parent < 0) return {Mat3::Identity(), body.centre};
  const sim::RigidHinge& h = tree.rigid.hinges[static_cast<std::size_t>(b.hinge)];
  const auto cube = static_cast<std::size_t>(2 * h.module + (b.holds_b ? 1 : 0));
  return {tree.assembly.cubes[cube].rotation, h.anchor};
}

// the joint's frame: the frame of the hinge's other cube, which is the child's at theta = 0
Pose joint_frame(const BodyTree& tree, const TreeBody& b) {
  const sim::RigidHinge& h = tree.rigid.hinges[static_cast<std::size_t>(b.hinge)];
  const auto cube = static_cast<std::size_t>(2 * h.module + (b.holds_b ? 0 : 1));
  return {tree.assembly.cubes[cube].rotation, h.anchor};
}

void write_box(detail::XmlWriter& w, std::string_view tag, const std::string& name, const Pose& pose,
               const std::string& size, bool material) {
  w.open(tag, {{"name", name}});
  w.leaf("origin", origin(pose));
  w.open("geometry");
  w.leaf("box", {{"size", size}});
  w.close();
  if (material) w.leaf("material", {{"name", "cube"}});
  w.close();
}

void write_link(detail::XmlWriter& w, const BodyTree& tree, const TreeBody& b) {
  const sim::RigidBody& body = tree.rigid.bodies[static_cast<std::size_t>(b.body)];
  const Pose frame = link_frame(tree, b);
  const Pose to_link = inverse(frame);
  const Mat3 i = frame.rotation.transpose() * body.inertia * frame.rotation;
  w.open("link", {{"name", b.name}});
  w.open("inertial");
  w.leaf("origin", {{"xyz", numbers(to_link.apply(body.centre))}, {"rpy", "0 0 0"}});
  w.leaf("mass", {{"value", number(body.mass)}});
  w.leaf("inertia", {{"ixx", number(i(0, 0))},
                     {"ixy", number(i(0, 1))},
                     {"ixz", number(i(0, 2))},
                     {"iyy", number(i(1, 1))},
                     {"iyz", number(i(1, 2))},
                     {"izz", number(i(2, 2))}});
  w.close();
  const std::string edge = number(tree.settings.cube_size);
  const std::string size = edge + " " + edge + " " + edge;
  for (int c : body.cubes) {
    const Pose cube = to_link * tree.assembly.cubes[static_cast<std::size_t>(c)];
    const std::string& name = tree.cube_names[static_cast<std::size_t>(c)];
    write_box(w, "visual", name, cube, size, true);
    write_box(w, "collision", name, cube, size, false);
  }
  w.close();
}

void write_joint(detail::XmlWriter& w, const BodyTree& tree, const TreeBody& b) {
  const TreeBody& parent = tree.order[static_cast<std::size_t>(b.parent)];
  const sim::RigidHinge& h = tree.rigid.hinges[static_cast<std::size_t>(b.hinge)];
  const sim::HingeControl& c = tree.controls[static_cast<std::size_t>(b.hinge)];
  const sim::Settings& s = tree.settings;
  const bool powered = c.kind == robot::Kind::powered;
  w.open("joint", {{"name", tree.paths[static_cast<std::size_t>(h.module)]}, {"type", "revolute"}});
  w.leaf("parent", {{"link", parent.name}});
  w.leaf("child", {{"link", b.name}});
  w.leaf("origin", origin(inverse(link_frame(tree, parent)) * joint_frame(tree, b)));
  w.leaf("axis", {{"xyz", b.holds_b ? "0 1 0" : "0 -1 0"}});
  w.leaf("limit", {{"lower", number(-core::kPi / 2)},
                   {"upper", number(core::kPi / 2)},
                   {"effort", number(powered ? s.torque_limit : 0.0)},
                   {"velocity", number(powered ? s.speed_limit : 0.0)}});
  if (powered) {
    w.leaf("adam:oscillator", {{"amplitude", number(c.amplitude)},
                               {"frequency", number(c.frequency)},
                               {"phase", number(c.phase)},
                               {"rest", number(c.rest)}});
  } else {
    w.leaf("dynamics", {{"damping", number(s.elastic_damping)}, {"friction", "0"}});
    w.leaf("adam:spring",
           {{"stiffness", number(s.elastic_stiffness)}, {"damping", number(s.elastic_damping)}, {"rest", number(c.rest)}});
  }
  w.close();
}

}  // namespace

std::string write_urdf(const BodyTree& tree) {
  const sim::Settings& s = tree.settings;
  const ServoActuator servo = servo_actuator(s);
  detail::XmlWriter w;
  w.comment("robot '" + tree.robot +
            "' exported by adam. Joint values are hinge angles (0 = straight); the robot starts with "
            "its root link at adam:start and every joint at its rest angle. The adam: tags carry the "
            "gait and the settings; see docs/export.md");
  w.open("robot", {{"name", tree.robot}, {"xmlns:adam", kUrdfNamespace}});
  const TreeBody& root = tree.order.front();
  w.leaf("adam:start", {{"link", root.name},
                        {"xyz", numbers(tree.rigid.bodies[static_cast<std::size_t>(root.body)].centre)},
                        {"rpy", "0 0 0"}});
  w.leaf("adam:servo", {{"kp", number(servo.kp)},
                        {"kv", number(servo.kv)},
                        {"torque_limit", number(servo.force_limit)},
                        {"speed_limit", number(servo.speed_limit)}});
  w.leaf("adam:simulation", {{"dt", number(s.dt)},
                             {"gravity", number(s.gravity)},
                             {"friction", number(s.friction)},
                             {"self_friction", number(s.self_friction)},
                             {"settle", number(s.settle)},
                             {"seconds", number(s.seconds)}});
  w.open("material", {{"name", "cube"}});
  w.leaf("color", {{"rgba", "0.8 0.45 0.2 1"}});
  w.close();
  for (const TreeBody& b : tree.order) write_link(w, tree, b);
  for (const TreeBody& b : tree.order)
    if (b.parent >= 0) write_joint(w, tree, b);
  w.close();
  return w.text();
}

}  // namespace adam::interop
