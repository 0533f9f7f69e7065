#include "script/ast.h"

#include <utility>

namespace adam::script {

Node::~Node() {
  // each node leaves this loop without children, so its own destructor does not recurse
  std::vector<Attach> pending = std::move(children);
  while (!pending.empty()) {
    std::vector<Attach> below = std::move(pending.back().node.children);
    pending.pop_back();
    for (auto& a : below) pending.push_back(std::move(a));
  }
}

}  // namespace adam::script
