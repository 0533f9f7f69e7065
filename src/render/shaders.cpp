#include "render/shaders.h"

#include "render/detail/embedded_shaders.h"

namespace adam::render {

const std::vector<std::string>& required_shader_names() {
  static const std::vector<std::string> names = {"lighting.glsl", "scene.vert",  "scene.frag",  "ground.vert", "ground.frag",
                                                 "sky.vert",      "sky.frag",    "shadow.vert", "shadow.frag"};
  return names;
}

const ShaderSources& builtin_shaders() {
  static const ShaderSources sources = [] {
    ShaderSources s;
    for (const auto& f : detail::embedded_shaders()) s.emplace(std::string(f.name), std::string(f.text));
    return s;
  }();
  return sources;
}

}  // namespace adam::render
