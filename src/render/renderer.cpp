#include "render/renderer.h"

// How a frame is drawn. The rasteriser is llvmpipe, on the CPU, where multisampling
// costs per sample over every pixel it covers, and shadow lookups are the dearest part
// of shading. So:
//   1. the shadow map is drawn from the light, around the cubes only;
//   2. the background (ground, trail, sky) is drawn once per pixel; only the patch of
//      ground the shadow map covers runs the shadowed ground shader, and the trail
//      smooths its own edges;
//   3. the robot is drawn 4x multisampled, on a transparent layer and only within the
//      rectangle it covers, then resolved;
//   4. both are read back and the layer is laid over the background (its colours are
//      premultiplied by coverage, so its edges blend smoothly into the ground).
// Besides the trail, the background has no edges that need smoothing but the horizon,
// which the fog already softens.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

#include "render/camera.h"
#include "render/detail/composite.h"
#include "render/detail/context.h"
#include "render/detail/frame.h"
#include "render/detail/gl.h"
#include "render/detail/meshes.h"
#include "render/detail/program.h"

namespace adam::render {

namespace {

using detail::Instance;

constexpr int kRodSegments = 16;

// [uniforms] looked up once per program; -1 (unused by that program) is ignored by GL
struct Program {
  GLuint id = 0;
  GLint view_projection = -1;
  GLint to_sun = -1;
  GLint eye = -1;
  GLint light_view_projection = -1;
  GLint shadow_map = -1;
  GLint shadow_texel = -1;
  GLint fog_distance = -1;
  GLint camera_to_world = -1;
  GLint tan_half_fov = -1;
};

Program locate(GLuint id) {
  Program p;
  p.id = id;
  p.view_projection = glGetUniformLocation(id, "u_view_projection");
  p.to_sun = glGetUniformLocation(id, "u_to_sun");
  p.eye = glGetUniformLocation(id, "u_eye");
  p.light_view_projection = glGetUniformLocation(id, "u_light_view_projection");
  p.shadow_map = glGetUniformLocation(id, "u_shadow_map");
  p.shadow_texel = glGetUniformLocation(id, "u_shadow_texel");
  p.fog_distance = glGetUniformLocation(id, "u_fog_distance");
  p.camera_to_world = glGetUniformLocation(id, "u_camera_to_world");
  p.tan_half_fov = glGetUniformLocation(id, "u_tan_half_fov");
  return p;
}

void set_matrix(GLint location, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();
  glUniformMatrix4fv(location, 1, GL_FALSE, f.data());
}

void set_vec3(GLint location, const core::Vec3& v) {
  glUniform3f(location, static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}

// [meshes] vertex data plus a stream of per-instance attributes (locations 2-6)
struct GpuMesh {
  GLuint vao = 0;
  GLuint instances = 0;
  GLsizei index_count = 0;
  std::size_t count = 0;  // instances in the stream
};

GpuMesh upload(const detail::Mesh& mesh) {
  GpuMesh g;
  GLuint vertices = 0;
  GLuint indices = 0;
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &vertices);
  glBindBuffer(GL_ARRAY_BUFFER, vertices);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)), mesh.vertices.data(),
               GL_STATIC_DRAW);
  const GLsizei stride = 6 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  glGenBuffers(1, &indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint16_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  g.index_count = static_cast<GLsizei>(mesh.indices.size());

  glGenBuffers(1, &g.instances);
  glBindBuffer(GL_ARRAY_BUFFER, g.instances);
  for (GLuint column = 0; column < 5; ++column) {
    const GLuint location = 2 + column;
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, 4, GL_FLOAT, GL_FALSE, sizeof(Instance),
                          reinterpret_cast<const void*>(column * 4 * sizeof(float)));
    glVertexAttribDivisor(location, 1);
  }
  glBindVertexArray(0);
  return g;
}

void fill(GpuMesh& mesh, const std::vector<Instance>& instances) {
  glBindBuffer(GL_ARRAY_BUFFER, mesh.instances);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(Instance)), instances.data(),
               GL_STREAM_DRAW);
  mesh.count = instances.size();
}

// what a shadow map was drawn from: the light's view and what casts; equal keys, equal maps
struct ShadowKey {
  Eigen::Matrix4d light = Eigen::Matrix4d::Zero();
  std::vector<Instance> cubes;
  std::vector<Instance> rods;
  bool valid = false;

  bool operator==(const ShadowKey& o) const {
    const auto same = [](const std::vector<Instance>& a, const std::vector<Instance>& b) {
      return a.size() == b.size() &&
             (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Instance)) == 0);
    };
    return valid && o.valid && light == o.light && same(cubes, o.cubes) && same(rods, o.rods);
  }
};

void draw(const GpuMesh& mesh) {
  if (mesh.count == 0) return;
  glBindVertexArray(mesh.vao);
  glDrawElementsInstanced(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_SHORT, nullptr,
                          static_cast<GLsizei>(mesh.count));
}

std::string hex(unsigned value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04x", value);
  return buf;
}

core::Diagnostic gl_error(const std::string& message) { return core::error_at("", 0, 0, message); }

// a framebuffer with a colour and optionally a depth (and stencil) renderbuffer
struct Target {
  GLuint fbo = 0;
  GLuint colour = 0;
  GLuint depth = 0;
};

GLenum make_target(Target& t, int width, int height, int samples, GLenum depth_format) {
  glGenFramebuffers(1, &t.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  glGenRenderbuffers(1, &t.colour);
  glBindRenderbuffer(GL_RENDERBUFFER, t.colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.colour);
  if (depth_format != GL_NONE) {
    glGenRenderbuffers(1, &t.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, t.depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, depth_format, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER,
                              depth_format == GL_DEPTH24_STENCIL8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                              GL_RENDERBUFFER, t.depth);
  }
  return glCheckFramebufferStatus(GL_FRAMEBUFFER);
}

// what the steps of one frame share, worked out from the scene before anything is drawn
struct Frame {
  const Camera& camera;
  double aspect;                    ///< width / height of the picture
  Eigen::Matrix4d view_projection;  ///< world to the camera's clip space
  detail::LightView light;
  float fog_distance;            ///< m
  bool multisample;              ///< whether the robot is drawn on a multisampled layer of its own
  detail::PixelRect robot_rect;  ///< where that layer is drawn; empty without multisampling
};

}  // namespace

struct Renderer::Impl {
  explicit Impl(detail::Context c) : context(std::move(c)) {}

  RendererDef def;
  detail::Context context;
  Program scene;
  Program shadowed_ground;
  Program ground;
  Program sky;
  Program shadow;
  GpuMesh cubes;
  GpuMesh trail;
  GpuMesh rods;
  GLuint ground_vao = 0;
  GLuint ground_corners = 0;  // two quads as triangle strips: the shadow patch, then all the ground
  GLuint empty_vao = 0;
  GLuint shadow_fbo = 0;
  GLuint shadow_map = 0;
  Target background;  // single-sampled, with depth and stencil: the picture is read from here
  Target robot;       // multisampled, with depth
  Target layer;       // single-sampled: the robot resolved
  std::vector<std::uint8_t> background_rgba;
  std::vector<std::uint8_t> layer_rgba;
  // what the shadow map holds: several cameras on one moment (media/views.h) draw it once
  ShadowKey shadow_drawn;
  ShadowKey shadow_wanted;

  core::Result<bool> build(const ShaderSources& shaders);
  core::Result<bool> make_framebuffers();

  // the steps of Renderer::render, in order; the background is ground, trail and sky
  Frame set_up(const Scene& drawn);
  void draw_shadow_map(const Frame& frame);
  void draw_background(const Frame& frame);
  void draw_ground(const Frame& frame);
  void draw_trail(const Frame& frame);
  void draw_sky(const Frame& frame);
  void draw_robot_layer(const Frame& frame);
  core::Result<core::Image> read_back(const Frame& frame);
  // a program made current with the frame's uniforms, and the robot drawn with it
  void use(const Program& p, const Frame& frame);
  void draw_robot(const Frame& frame);
};

core::Result<bool> Renderer::Impl::build(const ShaderSources& shaders) {
  struct Wanted {
    Program* program;
    const char* vertex;
    const char* fragment;
    const char* defines;
  };
  core::Diagnostics errors;
  for (const Wanted& w : {Wanted{&scene, "scene.vert", "scene.frag", ""},
                          Wanted{&shadowed_ground, "ground.vert", "ground.frag", "#define ADAM_SHADOWS 1\n"},
                          Wanted{&ground, "ground.vert", "ground.frag", ""}, Wanted{&sky, "sky.vert", "sky.frag", ""},
                          Wanted{&shadow, "shadow.vert", "shadow.frag", ""}}) {
    auto id = detail::build_program(shaders, w.vertex, w.fragment, w.defines);
    if (!id) {
      for (const auto& d : id.diagnostics()) errors.push_back(d);
      continue;
    }
    *w.program = locate(*id);
  }
  if (!errors.empty()) return errors;

  cubes = upload(detail::unit_cube());
  trail = upload(detail::unit_cube());
  rods = upload(detail::unit_cylinder(kRodSegments));

  glGenVertexArrays(1, &ground_vao);
  glBindVertexArray(ground_vao);
  glGenBuffers(1, &ground_corners);
  glBindBuffer(GL_ARRAY_BUFFER, ground_corners);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glGenVertexArrays(1, &empty_vao);
  glBindVertexArray(0);
  return make_framebuffers();
}

core::Result<bool> Renderer::Impl::make_framebuffers() {
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (def.samples > max_samples)
    return gl_error("multisampling with " + std::to_string(def.samples) + " samples is not supported (at most " +
                    std::to_string(max_samples) + ")");

  // the shadow map: depth only, compared in the shader through a sampler2DShadow
  const GLsizei s = def.shadow_map_size;
  glGenTextures(1, &shadow_map);
  glBindTexture(GL_TEXTURE_2D, shadow_map);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, s, s, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glGenFramebuffers(1, &shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_map, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) return gl_error("the shadow-map framebuffer is incomplete (" + hex(status) + ")");

  status = make_target(background, def.width, def.height, 0, GL_DEPTH24_STENCIL8);
  if (status != GL_FRAMEBUFFER_COMPLETE) return gl_error("the framebuffer is incomplete (" + hex(status) + ")");
  if (def.samples > 1) {
    status = make_target(robot, def.width, def.height, def.samples, GL_DEPTH_COMPONENT24);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      return gl_error("the multisampled framebuffer is incomplete (" + hex(status) + ")");
    status = make_target(layer, def.width, def.height, 0, GL_NONE);
    if (status != GL_FRAMEBUFFER_COMPLETE) return gl_error("the layer framebuffer is incomplete (" + hex(status) + ")");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) return gl_error("OpenGL error " + hex(error) + " while setting up the renderer");
  return true;
}

core::Result<Renderer> Renderer::create(const RendererDef& def, const ShaderSources& shaders) {
  const auto in = [](int v, int lo, int hi) { return v >= lo && v <= hi; };
  if (!in(def.width, core::kMinImageSide, core::kMaxImageSide) || !in(def.height, core::kMinImageSide, core::kMaxImageSide))
    return gl_error("image size " + std::to_string(def.width) + "x" + std::to_string(def.height) + " outside [" +
                    std::to_string(core::kMinImageSide) + ", " + std::to_string(core::kMaxImageSide) + "] per side");
  if (def.samples != 1 && def.samples != 2 && def.samples != 4 && def.samples != 8)
    return gl_error("multisampling " + std::to_string(def.samples) + " is not one of 1, 2, 4, 8");
  if (!in(def.shadow_map_size, 256, 4096))
    return gl_error("shadow map size " + std::to_string(def.shadow_map_size) + " outside [256, 4096]");

  auto context = detail::Context::create(3, 3, def.width, def.height);
  if (!context) return context.diagnostics();
  auto impl = std::make_unique<Impl>(std::move(context).value());
  impl->def = def;
  auto built = impl->build(shaders);
  if (!built) return built.diagnostics();
  return Renderer(std::move(impl));
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

int Renderer::width() const { return m_impl->def.width; }
int Renderer::height() const { return m_impl->def.height; }

std::string Renderer::description() const {
  m_impl->context.make_current();
  return m_impl->context.description();
}

core::Result<core::Image> Renderer::render(const Scene& scene) {
  Impl& r = *m_impl;
  if (!r.context.make_current()) return gl_error("cannot make the OSMesa context current");
  const Frame frame = r.set_up(scene);
  r.draw_shadow_map(frame);
  r.draw_background(frame);
  r.draw_robot_layer(frame);
  return r.read_back(frame);
}

// matrices, the light's view, the instances and the ground's corners
Frame Renderer::Impl::set_up(const Scene& drawn) {
  const int w = def.width;
  const int h = def.height;
  const Camera& camera = drawn.camera;
  const double aspect = static_cast<double>(w) / static_cast<double>(h);
  const Eigen::Matrix4d view_projection = projection_matrix(camera, aspect) * view_matrix(camera);
  const bool multisample = def.samples > 1;
  const double camera_distance = (camera.target - camera.eye).norm();
  Frame frame{.camera = camera,
              .aspect = aspect,
              .view_projection = view_projection,
              .light = detail::light_view(drawn, def.shadow_map_size),
              .fog_distance = static_cast<float>(std::max(4.0, 12.0 * camera_distance)),
              .multisample = multisample,
              .robot_rect = multisample ? detail::robot_pixels(drawn, view_projection, w, h) : detail::PixelRect{}};

  // about two pixels at least, whatever the distance
  const double pixel_per_metre = 2.0 * std::tan(core::deg_to_rad(camera.fov_y) / 2.0) / h;
  detail::Instances instances = detail::make_instances(drawn, 2.0 * pixel_per_metre);
  fill(cubes, instances.cubes);
  fill(trail, instances.trail);
  fill(rods, instances.rods);
  // the instances are in GL's buffers now: the key takes them over
  shadow_wanted = {frame.light.view_projection, std::move(instances.cubes), std::move(instances.rods), true};

  // the shadow patch, then a square of ground around the point looked at that reaches
  // far into the horizon fog
  float corners[16];
  for (std::size_t i = 0; i < 4; ++i) {
    corners[2 * i] = static_cast<float>(frame.light.patch[i].x());
    corners[2 * i + 1] = static_cast<float>(frame.light.patch[i].y());
  }
  const double half = camera.far * 0.7;
  for (std::size_t i = 0; i < 4; ++i) {
    corners[8 + 2 * i] = static_cast<float>(camera.target.x() + (i % 2 ? half : -half));
    corners[8 + 2 * i + 1] = static_cast<float>(camera.target.y() + (i / 2 ? half : -half));
  }
  glBindBuffer(GL_ARRAY_BUFFER, ground_corners);
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STREAM_DRAW);
  return frame;
}

// 1. the shadow map, which the steps after it read from texture unit 0
void Renderer::Impl::draw_shadow_map(const Frame& frame) {
  glActiveTexture(GL_TEXTURE0);
  if (shadow_drawn == shadow_wanted) {
    glBindTexture(GL_TEXTURE_2D, shadow_map);
    return;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glViewport(0, 0, def.shadow_map_size, def.shadow_map_size);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);
  glUseProgram(shadow.id);
  set_matrix(shadow.light_view_projection, frame.light.view_projection);
  draw(cubes);
  draw(rods);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBindTexture(GL_TEXTURE_2D, shadow_map);
  std::swap(shadow_drawn, shadow_wanted);  // the next set_up() refills the wanted key
}

void Renderer::Impl::use(const Program& p, const Frame& frame) {
  glUseProgram(p.id);
  set_matrix(p.view_projection, frame.view_projection);
  set_matrix(p.light_view_projection, frame.light.view_projection);
  set_vec3(p.to_sun, frame.light.to_sun);
  set_vec3(p.eye, frame.camera.eye);
  glUniform1i(p.shadow_map, 0);
  glUniform1f(p.shadow_texel, static_cast<float>(frame.light.texel));
  glUniform1f(p.fog_distance, frame.fog_distance);
}

void Renderer::Impl::draw_robot(const Frame& frame) {
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  use(scene, frame);
  draw(cubes);
  draw(rods);
  glDisable(GL_CULL_FACE);
}

// 2. the background; without multisampling the robot goes straight in, first, so
// that the ground behind it is not shaded
void Renderer::Impl::draw_background(const Frame& frame) {
  glBindFramebuffer(GL_FRAMEBUFFER, background.fbo);
  glViewport(0, 0, def.width, def.height);
  glClearStencil(0);
  glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);  // no colour clear: the sky covers what nothing else does
  if (!frame.multisample) draw_robot(frame);
  draw_ground(frame);
  draw_trail(frame);
  draw_sky(frame);
}

// the shadow patch marks its pixels in the stencil, so that the plain ground drawn
// next leaves them alone and nothing is shaded twice
void Renderer::Impl::draw_ground(const Frame& frame) {
  glEnable(GL_STENCIL_TEST);
  glBindVertexArray(ground_vao);
  if (frame.light.casts) {
    use(shadowed_ground, frame);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  use(ground, frame);
  glStencilFunc(GL_NOTEQUAL, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glDrawArrays(GL_TRIANGLE_STRIP, 4, 4);
  glDisable(GL_STENCIL_TEST);
}

// the trail over the ground, its soft sides blended
void Renderer::Impl::draw_trail(const Frame& frame) {
  use(scene, frame);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  draw(trail);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

// the sky, one triangle over the whole picture, behind everything drawn so far
void Renderer::Impl::draw_sky(const Frame& frame) {
  use(sky, frame);
  const Eigen::Matrix3f camera_to_world = view_matrix(frame.camera).block<3, 3>(0, 0).transpose().cast<float>();
  glUniformMatrix3fv(sky.camera_to_world, 1, GL_FALSE, camera_to_world.data());
  const double tan_half = std::tan(core::deg_to_rad(frame.camera.fov_y) / 2.0);
  glUniform2f(sky.tan_half_fov, static_cast<float>(tan_half * frame.aspect), static_cast<float>(tan_half));
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glBindVertexArray(empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

// 3. the robot, multisampled, on a transparent layer within the rectangle it covers
void Renderer::Impl::draw_robot_layer(const Frame& frame) {
  const detail::PixelRect& rect = frame.robot_rect;
  if (rect.empty()) return;
  glBindFramebuffer(GL_FRAMEBUFFER, robot.fbo);
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect.x0, rect.y0, rect.width(), rect.height());
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_robot(frame);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, robot.fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, layer.fbo);
  glBlitFramebuffer(rect.x0, rect.y0, rect.x1, rect.y1, rect.x0, rect.y0, rect.x1, rect.y1, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
}

// 4. read back (GL's rows start at the bottom) and lay the robot over the background
core::Result<core::Image> Renderer::Impl::read_back(const Frame& frame) {
  const int w = def.width;
  const int h = def.height;
  const detail::PixelRect& rect = frame.robot_rect;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, background.fbo);
  background_rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, background_rgba.data());
  if (!rect.empty()) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, layer.fbo);
    layer_rgba.resize(static_cast<std::size_t>(rect.width()) * static_cast<std::size_t>(rect.height()) * 4);
    glReadPixels(rect.x0, rect.y0, rect.width(), rect.height(), GL_RGBA, GL_UNSIGNED_BYTE, layer_rgba.data());
  }
  glBindVertexArray(0);
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) return gl_error("OpenGL error " + hex(error) + " while rendering");

  detail::lay_over(background_rgba, w, rect, layer_rgba);
  return detail::top_down_rgb(background_rgba, w, h);
}

}  // namespace adam::render
