#include "render/shaders.h"

namespace adam::render {

const std::vector<std::string>& required_shader_names() {
  static const std::vector<std::string> names = {"lighting.glsl", "scene.vert",  "scene.frag",  "ground.vert", "ground.frag",
                                                 "sky.vert",      "sky.frag",    "shadow.vert", "shadow.frag"};
  return names;
}

}  // namespace adam::render
