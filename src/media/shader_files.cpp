#include "media/shader_files.h"

#include <cerrno>
#include <cstring>
#include <sys/stat.h>

#include "core/files.h"
#include "core/limits.h"

namespace adam::media {

core::Result<render::ShaderSources> load_shaders(const std::string& dir) {
  if (dir.empty()) return render::builtin_shaders();
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0)
    return core::error_at(dir, 0, 0, std::string("cannot read the shader directory: ") + std::strerror(errno));
  if (!S_ISDIR(st.st_mode)) return core::error_at(dir, 0, 0, "cannot read the shader directory: not a directory");
  render::ShaderSources sources;
  core::Diagnostics errors;
  for (const auto& name : render::required_shader_names()) {
    auto text = core::read_text_file(dir + "/" + name, core::kMaxShaderBytes);
    if (!text) {
      for (const auto& d : text.diagnostics()) errors.push_back(d);
      continue;
    }
    sources[name] = std::move(text).value();
  }
  if (!errors.empty()) return errors;
  return sources;
}

}  // namespace adam::media
