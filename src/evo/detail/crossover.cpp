#include "evo/detail/crossover.h"

#include <algorithm>
#include <vector>

#include "evo/detail/placement.h"

namespace adam::evo {

namespace {

Crossover graft(const robot::Robot& mother, const robot::Robot& father, core::Rng& rng) {
  Crossover out;
  out.child = mother;
  const int nmother = static_cast<int>(mother.modules.size());
  out.mother_module = nmother > 1 ? rng.between(1, nmother - 1) : 0;

  // a non-root module always has its attaching face free in its own subtree; the
  // father's root only when one of its ten faces is free
  const std::vector<int> root_faces = robot::free_faces(father, 0);
  const int nfather = static_cast<int>(father.modules.size());
  if (root_faces.empty())
    out.father_module = rng.between(1, nfather - 1);
  else
    out.father_module = rng.between(0, nfather - 1);

  robot::Robot piece = robot::extract_subtree(father, out.father_module);
  if (out.mother_module > 0) {
    const robot::Module& limb = mother.modules[static_cast<std::size_t>(out.mother_module)];
    robot::Module& top = piece.modules.front();
    top.parent_face = limb.parent_face;
    top.orient = limb.orient;
    if (out.father_module > 0) {
      top.child_face = father.modules[static_cast<std::size_t>(out.father_module)].child_face;
    } else if (std::find(root_faces.begin(), root_faces.end(), limb.child_face) != root_faces.end()) {
      top.child_face = limb.child_face;
    } else {
      top.child_face = root_faces[rng.below(root_faces.size())];
    }
  }
  robot::replace_subtree(out.child, out.mother_module, piece);
  return out;
}

}  // namespace

Crossover crossover(const robot::Robot& mother, const robot::Robot& father, core::Rng& rng,
                    const robot::Geometry& geometry) {
  Crossover out;
  for (int t = 0; t < kPlacementDraws; ++t) {
    out = graft(mother, father, rng);
    if (!limb_intersects(out.child, out.mother_module, geometry)) break;
  }
  return out;
}

}  // namespace adam::evo
