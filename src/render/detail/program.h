#pragma once
// Compiling and linking GLSL programs, with the GL info log in the error.

#include <string>
#include <string_view>

#include "core/result.h"
#include "render/shaders.h"

namespace adam::render::detail {

/// The text handed to the compiler for shader `name`: the file itself with `defines`
/// (lines such as "#define X 1\n") after its #version line, and for a fragment shader
/// lighting.glsl after those. #line directives keep the log's numbers those of the
/// files: "0:LINE" is the shader, "1:LINE" lighting.glsl.
core::Result<std::string> shader_text(const ShaderSources& sources, const std::string& name,
                                      const std::string& defines = "");

/// A linked program of `vertex` and `fragment` (names in `sources`), both compiled with
/// `defines`; needs a current context. The error holds the file name and the
/// compiler's or linker's log.
core::Result<unsigned> build_program(const ShaderSources& sources, const std::string& vertex,
                                     const std::string& fragment, const std::string& defines = "");

}  // namespace adam::render::detail
