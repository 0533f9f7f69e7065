#pragma once
// Draws a Scene offscreen with OpenGL 3.3 core through OSMesa and reads the picture back.
// NOTE: a Renderer owns a GL context; use it from one thread at a time. Several
// renderers may live in one process.

#include <memory>
#include <string>

#include "core/image.h"
#include "core/result.h"
#include "render/scene.h"
#include "render/shaders.h"

namespace adam::render {

struct RendererDef {
  int width = 640;              ///< px, in [core::kMinImageSide, core::kMaxImageSide]
  int height = 480;             ///< px, in [core::kMinImageSide, core::kMaxImageSide]
  int samples = 4;              ///< multisampling per pixel: 1 (off), 2, 4 or 8
  int shadow_map_size = 512;    ///< texels per side, in [256, 4096]; it spans only the robot
};

class Renderer {
 public:
  /// A renderer with its own context, or why there is none: a bad size, no OSMesa
  /// context, or a shader that does not compile or link (with the GL info log).
  static core::Result<Renderer> create(const RendererDef& def, const ShaderSources& shaders);

  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  ~Renderer();

  /// The scene as an RGB image of the renderer's size, rows from the top.
  core::Result<core::Image> render(const Scene& scene);

  int width() const;
  int height() const;

  /// The GL version and renderer in use, for logs.
  std::string description() const;

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> m_impl;
};

}  // namespace adam::render
