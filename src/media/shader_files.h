#pragma once
// Where the renderer's shaders come from: the set built into the binary, or a directory
// of shader files (for working on the shaders without rebuilding).

#include <string>

#include "core/result.h"
#include "render/shaders.h"

namespace adam::media {

/// Every file of render::required_shader_names() read from `dir`; the built-in set when
/// `dir` is empty. Errors name the missing directory or file.
core::Result<render::ShaderSources> load_shaders(const std::string& dir);

}  // namespace adam::media
