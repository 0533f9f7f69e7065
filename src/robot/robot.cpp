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

std::vector<int> free_faces(const Robot& robot, int index) {
  bool used[kFaceCount] = {};
  const Module& m = robot.modules[static_cast<std::size_t>(index)];
  if (m.parent >= 0) used[m.child_face] = true;
  for (int c : children_of(robot, index)) used[robot.modules[static_cast<std::size_t>(c)].parent_face] = true;
  std::vector<int> out;
  for (int f = 0; f < kFaceCount; ++f)
    if (!used[f]) out.push_back(f);
  return out;
}

namespace {
void reset_attachment(Module& m) {
  m.parent = -1;
  m.parent_face = 0;
  m.child_face = 0;
  m.orient = 0;
}
}  // namespace

Robot extract_subtree(const Robot& robot, int index) {
  const auto begin = robot.modules.begin() + index;
  const auto end = robot.modules.begin() + subtree_end(robot, index);
  Robot out{robot.name, std::vector<Module>(begin, end)};
  for (auto& m : out.modules) m.parent -= index;
  reset_attachment(out.modules.front());
  return out;
}

void remove_subtree(Robot& robot, int index) {
  const int end = subtree_end(robot, index);
  const int removed = end - index;
  robot.modules.erase(robot.modules.begin() + index, robot.modules.begin() + end);
  // later modules hang below modules before `index` or after the removed range
  for (auto& m : robot.modules)
    if (m.parent >= end) m.parent -= removed;
}

void replace_subtree(Robot& robot, int index, const Robot& piece) {
  const int end = subtree_end(robot, index);
  const int shift = static_cast<int>(piece.modules.size()) - (end - index);
  const int parent = robot.modules[static_cast<std::size_t>(index)].parent;
  std::vector<Module> inserted = piece.modules;
  for (std::size_t k = 1; k < inserted.size(); ++k) inserted[k].parent += index;
  inserted.front().parent = parent;
  if (parent < 0) reset_attachment(inserted.front());
  for (auto& m : robot.modules)
    if (m.parent >= end) m.parent += shift;
  robot.modules.erase(robot.modules.begin() + index, robot.modules.begin() + end);
  robot.modules.insert(robot.modules.begin() + index, inserted.begin(), inserted.end());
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

bool same_body(const Robot& a, const Robot& b) {
  if (a.modules.size() != b.modules.size()) return false;
  for (std::size_t i = 0; i < a.modules.size(); ++i) {
    const Module& x = a.modules[i];
    const Module& y = b.modules[i];
    if (x.kind != y.kind || x.parent != y.parent || x.parent_face != y.parent_face ||
        x.child_face != y.child_face || x.orient != y.orient)
      return false;
  }
  return true;
}

bool identical(const Robot& a, const Robot& b) {
  if (a.name != b.name || !same_body(a, b)) return false;
  for (std::size_t i = 0; i < a.modules.size(); ++i) {
    const Module& x = a.modules[i];
    const Module& y = b.modules[i];
    if (!same_bits(x.angle, y.angle) || !same_bits(x.amplitude, y.amplitude) ||
        !same_bits(x.frequency, y.frequency) || !same_bits(x.phase, y.phase))
      return false;
  }
  return true;
}

}  // namespace adam::robot
