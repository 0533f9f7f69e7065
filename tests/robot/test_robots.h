#pragma once
// Small robots built by hand for the robot tests.

#include "robot/robot.h"

namespace adam::robot::testing {

inline Module child(int parent, int parent_face, int child_face, int orient = 0, Kind kind = Kind::rigid,
                    double angle = 0) {
  Module m;
  m.kind = kind;
  m.angle = angle;
  m.parent = parent;
  m.parent_face = parent_face;
  m.child_face = child_face;
  m.orient = orient;
  return m;
}

inline Module root(Kind kind = Kind::rigid, double angle = 0) {
  Module m;
  m.kind = kind;
  m.angle = angle;
  return m;
}

}  // namespace adam::robot::testing
