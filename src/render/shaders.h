#pragma once
// GLSL sources by file name ("scene.vert"). The renderer takes text, never paths: the
// built-in set is compiled into the binary from shaders/, and app may load another set
// from a directory for development.

#include <map>
#include <string>
#include <vector>

namespace adam::render {

using ShaderSources = std::map<std::string, std::string, std::less<>>;

/// The file names a ShaderSources must hold. Each file starts with a #version line;
/// lighting.glsl is inserted after that line of every fragment shader.
const std::vector<std::string>& required_shader_names();

/// The shaders of shaders/ as they were at build time.
const ShaderSources& builtin_shaders();

}  // namespace adam::render
