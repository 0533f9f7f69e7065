// The URDF export read back: check_urdf accepts it and prints the robot's tree of links,
// and its joints, put at their rest angles, place every cube, centre and inertia where
// Adam's start pose has them.

#include "interop/urdf.h"

#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <sys/wait.h>

#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

#include "support/files.h"
#include "test_robots.h"

namespace adam::interop {
namespace {

using core::Mat3;
using core::Pose;
using core::Vec3;
using testing::TestRobot;

constexpr double kTolerance = 1e-9;

// [the file read back with libxml2]

struct UrdfJoint {
  std::string name, parent, child;
  Pose origin;
  Vec3 axis = Vec3::Zero();
  double lower = 0, upper = 0, effort = 0, velocity = 0;
  std::map<std::string, double> oscillator, spring;  ///< adam:oscillator, adam:spring
};

struct UrdfLink {
  double mass = 0;
  Vec3 com = Vec3::Zero();  ///< in the link's frame
  Mat3 inertia = Mat3::Zero();
  std::map<std::string, Pose> visuals, collisions;  ///< by name
};

struct Urdf {
  std::string error;
  std::map<std::string, UrdfLink> links;
  std::vector<UrdfJoint> joints;
  std::string start_link;
  Pose start;
  std::map<std::string, double> servo, simulation;
};

std::string attr(xmlNode* n, const char* name) {
  xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(name));
  std::string out = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return out;
}
double number(xmlNode* n, const char* name) { return std::stod(attr(n, name)); }
Vec3 vec(const std::string& text) {
  std::istringstream in(text);
  Vec3 v;
  in >> v.x() >> v.y() >> v.z();
  return v;
}
bool is(xmlNode* n, const char* name) {
  return n->type == XML_ELEMENT_NODE && std::string(reinterpret_cast<const char*>(n->name)) == name;
}
bool is_adam(xmlNode* n, const char* name) {
  return is(n, name) && n->ns && std::string(reinterpret_cast<const char*>(n->ns->href)) == kUrdfNamespace;
}
std::map<std::string, double> attributes(xmlNode* n) {
  std::map<std::string, double> out;
  for (xmlAttr* a = n->properties; a; a = a->next) {
    const std::string key = reinterpret_cast<const char*>(a->name);
    if (key != "link") out[key] = number(n, key.c_str());
  }
  return out;
}

// URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll)
Pose origin_of(xmlNode* n) {
  const Vec3 rpy = vec(attr(n, "rpy"));
  const Mat3 r = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                     .toRotationMatrix();
  return {r, vec(attr(n, "xyz"))};
}

xmlNode* child(xmlNode* n, const char* name) {
  for (xmlNode* c = n->children; c; c = c->next)
    if (is(c, name)) return c;
  return nullptr;
}

Urdf read_urdf(const std::string& text) {
  Urdf out;
  xmlDoc* doc = xmlReadMemory(text.data(), static_cast<int>(text.size()), "robot.urdf", "UTF-8",
                              XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
  if (!doc) {
    out.error = "not well-formed XML";
    return out;
  }
  xmlNode* robot = xmlDocGetRootElement(doc);
  for (xmlNode* n = robot->children; n; n = n->next) {
    if (is(n, "link")) {
      UrdfLink& link = out.links[attr(n, "name")];
      xmlNode* inertial = child(n, "inertial");
      link.com = origin_of(child(inertial, "origin")).position;
      link.mass = number(child(inertial, "mass"), "value");
      xmlNode* i = child(inertial, "inertia");
      link.inertia << number(i, "ixx"), number(i, "ixy"), number(i, "ixz"), number(i, "ixy"), number(i, "iyy"),
          number(i, "iyz"), number(i, "ixz"), number(i, "iyz"), number(i, "izz");
      for (xmlNode* c = n->children; c; c = c->next) {
        if (is(c, "visual")) link.visuals[attr(c, "name")] = origin_of(child(c, "origin"));
        if (is(c, "collision")) link.collisions[attr(c, "name")] = origin_of(child(c, "origin"));
      }
    } else if (is(n, "joint")) {
      UrdfJoint j;
      j.name = attr(n, "name");
      j.parent = attr(child(n, "parent"), "link");
      j.child = attr(child(n, "child"), "link");
      j.origin = origin_of(child(n, "origin"));
      j.axis = vec(attr(child(n, "axis"), "xyz"));
      xmlNode* limit = child(n, "limit");
      j.lower = number(limit, "lower");
      j.upper = number(limit, "upper");
      j.effort = number(limit, "effort");
      j.velocity = number(limit, "velocity");
      for (xmlNode* c = n->children; c; c = c->next) {
        if (is_adam(c, "oscillator")) j.oscillator = attributes(c);
        if (is_adam(c, "spring")) j.spring = attributes(c);
      }
      out.joints.push_back(std::move(j));
    } else if (is_adam(n, "start")) {
      out.start_link = attr(n, "link");
      out.start = origin_of(n);
    } else if (is_adam(n, "servo")) {
      out.servo = attributes(n);
    } else if (is_adam(n, "simulation")) {
      out.simulation = attributes(n);
    }
  }
  xmlFreeDoc(doc);
  return out;
}

// [check_urdf]

struct Run {
  int code = -1;
  std::string out;
};

// check_urdf on each file, one shell for all of them: its exit code and what it printed
std::vector<Run> check_urdf(const std::vector<std::string>& files) {
  std::string script = "for f in";
  for (const auto& f : files) script += " '" + f + "'";
  script += "; do check_urdf \"$f\" 2>&1; echo \"@@ $?\"; done";
  std::vector<Run> runs;
  FILE* p = popen(script.c_str(), "r");
  if (!p) return runs;
  std::string all;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) all.append(buf, n);
  pclose(p);
  std::istringstream in(all);
  std::string line;
  Run r;
  while (std::getline(in, line)) {
    if (line.rfind("@@ ", 0) == 0) {
      r.code = std::stoi(line.substr(3));
      runs.push_back(std::move(r));
      r = Run{};
    } else {
      r.out += line + "\n";
    }
  }
  return runs;
}

// check_urdf prints "root Link: NAME has N child(ren)" and then "child(k):  NAME" lines
// indented four spaces per level; each link's parent from that
std::map<std::string, std::string> printed_tree(const std::string& out, std::string& root) {
  std::map<std::string, std::string> parent;
  std::vector<std::string> chain;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("root Link: ", 0) == 0) {
      root = line.substr(11, line.find(" has ") - 11);
      chain = {root};
      continue;
    }
    const auto mark = line.find("child(");
    if (chain.empty() || mark == std::string::npos) continue;
    const std::size_t depth = mark / 4;
    const std::string name = line.substr(line.find("):  ") + 4);
    chain.resize(depth);
    parent[name] = chain.back();
    chain.push_back(name);
  }
  return parent;
}

void expect_check_urdf_agrees(const std::vector<testing::TestRobot>& robots) {
  const testing::TempDir dir;
  std::vector<BodyTree> trees;
  std::vector<std::string> files;
  for (const auto& t : robots) {
    auto tree = body_tree(t.robot, t.paths, sim::Settings{});
    ASSERT_TRUE(tree.ok()) << t.label;
    files.push_back(dir / ("robot" + std::to_string(files.size()) + ".urdf"));
    testing::write_file(files.back(), write_urdf(*tree));
    trees.push_back(std::move(tree).value());
  }
  const std::vector<Run> runs = check_urdf(files);
  ASSERT_EQ(runs.size(), robots.size()) << "is check_urdf installed (liburdfdom-tools)?";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    SCOPED_TRACE(robots[i].label);
    const Run& r = runs[i];
    const BodyTree& tree = trees[i];
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("Successfully Parsed XML"), std::string::npos) << r.out;
    std::string root;
    const auto parent = printed_tree(r.out, root);
    EXPECT_EQ(root, tree.order.front().name) << r.out;
    std::map<std::string, std::string> expected;
    for (const TreeBody& b : tree.order)
      if (b.parent >= 0) expected[b.name] = tree.order[static_cast<std::size_t>(b.parent)].name;
    EXPECT_EQ(parent, expected) << r.out;
  }
}

// [the kinematics]

Mat3 about(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

// every link placed from the root's start pose down the joints at `angle` of each
std::map<std::string, Pose> link_poses(const Urdf& urdf, const std::function<double(const UrdfJoint&)>& angle) {
  std::map<std::string, Pose> pose{{urdf.start_link, urdf.start}};
  for (const UrdfJoint& j : urdf.joints) {
    if (!pose.count(j.parent)) {
      ADD_FAILURE() << j.name << ": parent after child";
      continue;
    }
    pose[j.child] = pose[j.parent] * j.origin * Pose{about(j.axis, angle(j)), Vec3::Zero()};
  }
  return pose;
}

void expect_urdf_agrees(const TestRobot& t, const sim::Settings& s) {
  SCOPED_TRACE(t.label);
  auto made = body_tree(t.robot, t.paths, s);
  ASSERT_TRUE(made.ok()) << core::format_all(made.diagnostics());
  const BodyTree& tree = *made;
  const Urdf urdf = read_urdf(write_urdf(tree));
  ASSERT_TRUE(urdf.error.empty()) << urdf.error;
  ASSERT_EQ(urdf.links.size(), tree.rigid.bodies.size());
  ASSERT_EQ(urdf.joints.size(), tree.rigid.hinges.size());

  // at their rest angles the joints give the start pose
  EXPECT_EQ(urdf.start_link, tree.order.front().name);
  const auto pose = link_poses(urdf, [](const UrdfJoint& j) {
    return j.oscillator.count("rest") ? j.oscillator.at("rest") : j.spring.at("rest");
  });
  for (const TreeBody& b : tree.order) {
    const sim::RigidBody& body = tree.rigid.bodies[static_cast<std::size_t>(b.body)];
    ASSERT_TRUE(urdf.links.count(b.name)) << b.name;
    const UrdfLink& link = urdf.links.at(b.name);
    const Pose& frame = pose.at(b.name);
    EXPECT_NEAR(link.mass, body.mass, kTolerance * body.mass) << b.name;
    EXPECT_LE((frame.apply(link.com) - body.centre).norm(), kTolerance) << b.name;
    const Mat3 inertia = frame.rotation * link.inertia * frame.rotation.transpose();
    EXPECT_LE(testing::relative_error(inertia, body.inertia), kTolerance) << b.name;
    ASSERT_EQ(link.visuals.size(), body.cubes.size());
    for (int c : body.cubes) {
      const std::string& name = tree.cube_names[static_cast<std::size_t>(c)];
      const core::Pose& cube = tree.assembly.cubes[static_cast<std::size_t>(c)];
      ASSERT_TRUE(link.visuals.count(name) && link.collisions.count(name)) << name;
      for (const Pose& local : {link.visuals.at(name), link.collisions.at(name)}) {
        const Pose world = frame * local;
        EXPECT_LE((world.position - cube.position).norm(), kTolerance) << name;
        EXPECT_LE((world.rotation - cube.rotation).cwiseAbs().maxCoeff(), kTolerance) << name;
      }
    }
  }

  // each joint: a module's hinge whose value is its angle, with its gait or its spring
  for (const UrdfJoint& j : urdf.joints) {
    const auto module = std::find(tree.paths.begin(), tree.paths.end(), j.name) - tree.paths.begin();
    ASSERT_LT(module, static_cast<long>(tree.paths.size())) << j.name;
    const robot::Module& m = t.robot.modules[static_cast<std::size_t>(module)];
    EXPECT_DOUBLE_EQ(j.lower, -core::kPi / 2);
    EXPECT_DOUBLE_EQ(j.upper, core::kPi / 2);
    // the child turns so that the module's cube B turns by +theta relative to A
    const Pose& parent = pose.at(j.parent);
    const Pose& child = pose.at(j.child);
    const Vec3 world_axis = child.rotation * j.axis;
    const auto b_body = tree.rigid.cube_body[static_cast<std::size_t>(2 * module + 1)];
    const bool child_holds_b =
        std::find_if(tree.order.begin(), tree.order.end(), [&](const TreeBody& b) { return b.name == j.child; })->body ==
        b_body;
    const Vec3 module_y = tree.assembly.modules[static_cast<std::size_t>(module)].rotation.col(1);
    EXPECT_LE((world_axis - (child_holds_b ? module_y : Vec3(-module_y))).norm(), kTolerance) << j.name;
    EXPECT_LE((parent.apply(j.origin.position) - tree.assembly.modules[static_cast<std::size_t>(module)].position).norm(),
              kTolerance)
        << j.name;
    if (m.kind == robot::Kind::powered) {
      EXPECT_EQ(j.effort, s.torque_limit);
      EXPECT_EQ(j.velocity, s.speed_limit);
      EXPECT_DOUBLE_EQ(j.oscillator.at("amplitude"), core::deg_to_rad(m.amplitude)) << j.name;
      EXPECT_DOUBLE_EQ(j.oscillator.at("frequency"), m.frequency) << j.name;
      EXPECT_DOUBLE_EQ(j.oscillator.at("phase"), core::deg_to_rad(m.phase)) << j.name;
      EXPECT_DOUBLE_EQ(j.oscillator.at("rest"), core::deg_to_rad(m.angle)) << j.name;
    } else {
      EXPECT_EQ(m.kind, robot::Kind::elastic) << j.name;
      EXPECT_EQ(j.effort, 0);
      EXPECT_EQ(j.spring.at("stiffness"), s.elastic_stiffness) << j.name;
      EXPECT_EQ(j.spring.at("damping"), s.elastic_damping) << j.name;
    }
  }
  EXPECT_EQ(urdf.servo.at("kp"), s.motor_stiffness);
  EXPECT_EQ(urdf.servo.at("kv"), s.motor_damping);
  EXPECT_EQ(urdf.simulation.at("dt"), s.dt);
  EXPECT_EQ(urdf.simulation.at("friction"), s.friction);
  EXPECT_EQ(urdf.simulation.at("self_friction"), s.self_friction);
}

TEST(Urdf, TheExamplesPlaceEveryCubeAtItsStartPose) {
  for (const auto& t : testing::example_robots()) expect_urdf_agrees(t, sim::Settings{});
}

TEST(Urdf, AThousandRandomRobotsPlaceEveryCubeAtItsStartPose) {
  for (const auto& t : testing::random_robots(1000, 31)) expect_urdf_agrees(t, sim::Settings{});
}

// a joint's value is the hinge angle theta: at any angles, the links put the cubes where
// Adam's assembly at those angles puts them
TEST(Urdf, JointValuesAreHingeAngles) {
  core::Rng rng(51);
  auto robots = testing::example_robots();
  for (auto& t : testing::random_robots(300, 52)) robots.push_back(std::move(t));
  for (const auto& t : robots) {
    SCOPED_TRACE(t.label);
    const auto tree = body_tree(t.robot, t.paths, sim::Settings{});
    ASSERT_TRUE(tree.ok());
    const Urdf urdf = read_urdf(write_urdf(*tree));
    const testing::Bent b = testing::bent(t.robot, {}, rng);
    const auto pose = link_poses(urdf, [&](const UrdfJoint& j) {
      const auto m = std::find(tree->paths.begin(), tree->paths.end(), j.name) - tree->paths.begin();
      return core::deg_to_rad(b.robot.modules[static_cast<std::size_t>(m)].angle);
    });
    for (const TreeBody& body : tree->order)
      for (int c : tree->rigid.bodies[static_cast<std::size_t>(body.body)].cubes) {
        const std::string& name = tree->cube_names[static_cast<std::size_t>(c)];
        const Pose world = pose.at(body.name) * urdf.links.at(body.name).visuals.at(name);
        EXPECT_LE((world.position - b.cubes[static_cast<std::size_t>(c)].position).norm(), kTolerance) << name;
        EXPECT_LE((world.rotation - b.cubes[static_cast<std::size_t>(c)].rotation).cwiseAbs().maxCoeff(), kTolerance)
            << name;
      }
  }
}

TEST(Urdf, RobotsOfAHundredModulesPlaceEveryCubeAtItsStartPose) {
  const auto robots = testing::random_robots(3, 33, {}, 100, 100);
  for (const auto& t : robots) expect_urdf_agrees(t, sim::Settings{});
  expect_check_urdf_agrees(robots);
}

TEST(Urdf, CheckUrdfAcceptsEveryExampleAndPrintsItsTree) {
  const auto robots = testing::example_robots();
  ASSERT_GE(robots.size(), 5u);
  expect_check_urdf_agrees(robots);
}

TEST(Urdf, CheckUrdfAcceptsAThousandRandomRobotsAndPrintsTheirTrees) {
  expect_check_urdf_agrees(testing::random_robots(1000, 32));
}

}  // namespace
}  // namespace adam::interop
