#include "robot/robot.h"

#include <cstring>

namespace adam::robot {

int subtree_end(const Robot& robot, int index) {
  // in preorder the subtree ends at the first later module whose parent lies before it
  const int n = static_cast<int>(robot.modules.size());
  int end = index + 1;
  while (end < n && robot.modules[static_cast<std::size_t>(end)].parent >= index) ++end;
  return end;
}

std::vector<int> children_of(const Robot& robot, int index) {
  std::vector<int> out;
  const int end = subtree_end(robot, index);
  for (int i = index + 1; i < end; ++i)
    if (robot.modules[static_cast<std::size_t>(i)].parent == index) out.push_back(i);
  return out;
}

int add_child(Robot& robot, int parent, Module child) {
  const int at = subtree_end(robot, parent);
  child.parent = parent;
  for (auto& m : robot.modules)
    if (m.parent >= at) ++m.parent;
  robot.modules.insert(robot.modules.begin() + at, child);
  return at;
}

std::string default_name(int index) {
  return "m" + std::to_string(index);
}

std::vector<std::string> default_names(const Robot& robot) {
  std::vector<std::string> names;
  names.reserve(robot.modules.size());
  for (std::size_t i = 0; i < robot.modules.size(); ++i) names.push_back(default_name(static_cast<int>(i)));
  return names;
}

void clear_unused_control(Robot& robot) {
  for (auto& m : robot.modules) {
    if (m.kind == Kind::powered) continue;
    m.amplitude = kDefaultAmplitude;
    m.frequency = kDefaultFrequency;
    m.phase = kDefaultPhase;
  }
}

namespace {
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

bool identical(const Robot& a, const Robot& b) {
  if (a.name != b.name || a.modules.size() != b.modules.size()) return false;
  for (std::size_t i = 0; i < a.modules.size(); ++i) {
    const Module& x = a.modules[i];
    const Module& y = b.modules[i];
    if (x.kind != y.kind || x.parent != y.parent || x.parent_face != y.parent_face ||
        x.child_face != y.child_face || x.orient != y.orient)
      return false;
    if (!same_bits(x.angle, y.angle) || !same_bits(x.amplitude, y.amplitude) ||
        !same_bits(x.frequency, y.frequency) || !same_bits(x.phase, y.phase))
      return false;
  }
  return true;
}

}  // namespace adam::robot
