#pragma once
// The Robot tree: the genotype that evolution works on and that scripts describe.
// Modules are stored in depth-first preorder, so module 0 is the root and the subtree
// of module i is the contiguous range [i, subtree_end(i)).

#include <string>
#include <vector>

#include "robot/module.h"

namespace adam::robot {

/// Unset control fields, as docs/script.md defines them.
inline constexpr double kDefaultAmplitude = 0.0;
inline constexpr double kDefaultFrequency = 1.0;
inline constexpr double kDefaultPhase = 0.0;

struct Module {
  Kind kind = Kind::rigid;
  double angle = 0.0;                     ///< deg, initial hinge angle, in [-90, 90]
  double amplitude = kDefaultAmplitude;   ///< deg, >= 0; used when powered
  double frequency = kDefaultFrequency;   ///< Hz, >= 0; used when powered
  double phase = kDefaultPhase;           ///< deg; used when powered

  // attachment to the parent; unused (parent = -1) for the root
  int parent = -1;       ///< index of the parent module, < own index
  int parent_face = 0;   ///< face of the parent, in [0, 10)
  int child_face = 0;    ///< face of this module laid on it, in [0, 10)
  int orient = 0;        ///< quarter turns, in [0, 4)

  bool operator==(const Module&) const = default;
};

struct Robot {
  std::string name = "unnamed";
  std::vector<Module> modules;  ///< (nmodule) depth-first preorder; [0] is the root

  bool operator==(const Robot&) const = default;
};

/// One past the last module of the subtree rooted at `index`.
int subtree_end(const Robot& robot, int index);

/// Direct children of `index`, in order.
std::vector<int> children_of(const Robot& robot, int index);

/// Adds `child` (its attachment fields set, `parent` ignored) as the last child of
/// `parent`, keeping preorder; returns the new module's index.
int add_child(Robot& robot, int parent, Module child);

/// Faces of module `index` that hold nothing (neither its parent nor a child), ascending.
std::vector<int> free_faces(const Robot& robot, int index);

/// The subtree rooted at `index` as a robot of its own, named like `robot`. Its root's
/// attachment fields are reset to those of a root (parent -1, faces 0, orient 0).
Robot extract_subtree(const Robot& robot, int index);

/// Removes module `index` and everything attached to it, keeping preorder; `index` must
/// not be the root (0).
void remove_subtree(Robot& robot, int index);

/// Puts `piece` where the subtree rooted at `index` was, keeping preorder and the position
/// among its siblings. The piece's root gets the replaced module's parent; its parent_face,
/// child_face and orient are taken from piece.modules[0] as given, so set them first. With
/// `index` 0 the result is the piece itself (root attachment reset), named like `robot`.
void replace_subtree(Robot& robot, int index, const Robot& piece);

/// The default name of module `index`: "m0", "m1", ... (preorder).
std::string default_name(int index);

/// Default names of all modules, the paths of a robot that carries no names.
std::vector<std::string> default_names(const Robot& robot);

/// Control fields of non-powered modules reset to their unset values, so that two
/// robots that behave the same compare equal and print the same.
void clear_unused_control(Robot& robot);

/// The same body: the same modules, kinds and attachments, whatever their initial angles
/// and control.
bool same_body(const Robot& a, const Robot& b);

/// Bitwise equality of every double (distinguishes 0.0 from -0.0), for round-trip tests.
bool identical(const Robot& a, const Robot& b);

}  // namespace adam::robot
