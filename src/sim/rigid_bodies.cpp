#include "sim/rigid_bodies.h"

#include "sim/detail/body_plan.h"

namespace adam::sim {

using core::Mat3;
using core::Vec3;

namespace {

// what dMassTranslate adds to an inertia about the origin when the mass moves by d from it
Mat3 parallel_axis(double mass, const Vec3& d) {
  return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

}  // namespace

RigidBodies rigid_bodies(const robot::Robot& robot, const robot::Assembly& assembly,
                         const robot::Geometry& geometry) {
  const detail::BodyPlan plan = detail::plan_bodies(robot);
  const double edge = geometry.edge;
  const double m = geometry.cube_mass;
  // dMassSetBoxTotal: a solid box about its centre, in its own axes
  const Mat3 box = (m / 12.0) * (edge * edge + edge * edge) * Mat3::Identity();

  RigidBodies out;
  out.cube_body = plan.cube_body;
  out.cube_offset.resize(assembly.cubes.size());
  for (const auto& cubes : plan.bodies) {
    RigidBody body;
    body.cubes = cubes;
    for (int c : cubes) body.centre += assembly.cubes[static_cast<std::size_t>(c)].position;
    body.centre /= static_cast<double>(cubes.size());
    // each cube turned into the world's axes (dMassRotate), moved to its offset
    // (dMassTranslate) and summed (dMassAdd)
    Vec3 moment = Vec3::Zero();
    for (int c : cubes) {
      const core::Pose& cube = assembly.cubes[static_cast<std::size_t>(c)];
      const Vec3 off = cube.position - body.centre;
      body.inertia += cube.rotation * box * cube.rotation.transpose() + parallel_axis(m, off);
      body.mass += m;
      moment += m * off;
      out.cube_offset[static_cast<std::size_t>(c)] = {cube.rotation, off};
    }
    // the world moves the mass's centre onto the frame's origin, a few ulps away
    const Vec3 c = moment / body.mass;
    body.inertia -= parallel_axis(body.mass, c);
    out.total_mass += body.mass;
    out.bodies.push_back(std::move(body));
  }
  for (const auto& h : plan.hinges) {
    const core::Pose& frame = assembly.modules[static_cast<std::size_t>(h.module)];
    out.hinges.push_back({h.module, h.body_a, h.body_b, frame.position, frame.rotation.col(1)});
  }
  return out;
}

}  // namespace adam::sim
