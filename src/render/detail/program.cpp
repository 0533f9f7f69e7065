#include "render/detail/program.h"

#include <vector>

#include "render/detail/gl.h"

namespace adam::render::detail {

namespace {

constexpr std::string_view kLightingName = "lighting.glsl";

bool is_fragment(std::string_view name) { return name.size() >= 5 && name.substr(name.size() - 5) == ".frag"; }

std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return "(the log is empty)";
  std::string log(static_cast<std::size_t>(length), '\0');
  if (is_program)
    glGetProgramInfoLog(object, length, nullptr, log.data());
  else
    glGetShaderInfoLog(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

core::Diagnostic shader_error(const std::string& name, const std::string& message) {
  return core::error_at(name, 0, 0, message);
}

core::Result<GLuint> compile(const ShaderSources& sources, const std::string& name, GLenum type,
                             const std::string& defines) {
  auto text = shader_text(sources, name, defines);
  if (!text) return text.diagnostics();
  const GLuint shader = glCreateShader(type);
  const char* source = text->c_str();
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = info_log(shader, false);
    glDeleteShader(shader);
    return shader_error(name, "shader does not compile:\n" + log);
  }
  return shader;
}

}  // namespace

core::Result<std::string> shader_text(const ShaderSources& sources, const std::string& name,
                                      const std::string& defines) {
  const auto it = sources.find(name);
  if (it == sources.end()) return shader_error(name, "shader is missing from the shader set");
  const std::string& text = it->second;
  if (text.rfind("#version", 0) != 0) return shader_error(name, "shader must start with a #version line");
  const auto end_of_version = text.find('\n');
  if (end_of_version == std::string::npos) return shader_error(name, "shader holds nothing after its #version line");
  const std::string version = text.substr(0, end_of_version + 1);
  const std::string body = text.substr(end_of_version + 1);
  if (!is_fragment(name)) return defines.empty() ? text : version + defines + "#line 2 0\n" + body;
  const auto lighting = sources.find(kLightingName);
  if (lighting == sources.end()) return shader_error(std::string(kLightingName), "shader is missing from the shader set");
  return version + defines + "#line 1 1\n" + lighting->second + "\n#line 2 0\n" + body;
}

core::Result<unsigned> build_program(const ShaderSources& sources, const std::string& vertex,
                                     const std::string& fragment, const std::string& defines) {
  auto vs = compile(sources, vertex, GL_VERTEX_SHADER, defines);
  if (!vs) return vs.diagnostics();
  auto fs = compile(sources, fragment, GL_FRAGMENT_SHADER, defines);
  if (!fs) {
    glDeleteShader(*vs);
    return fs.diagnostics();
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  glLinkProgram(program);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = info_log(program, true);
    glDeleteProgram(program);
    return shader_error(vertex + " + " + fragment, "shaders do not link:\n" + log);
  }
  return program;
}

}  // namespace adam::render::detail
