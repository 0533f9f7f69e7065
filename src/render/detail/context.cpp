#include "render/detail/context.h"

#include <utility>

#include "render/detail/gl.h"

namespace adam::render::detail {

namespace {
std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "?";
}
}  // namespace

core::Result<Context> Context::create(int major, int minor, int width, int height) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                            OSMESA_DEPTH_BITS, 24,
                            OSMESA_STENCIL_BITS, 8,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, major,
                            OSMESA_CONTEXT_MINOR_VERSION, minor,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context)
    return core::error_at("", 0, 0,
                          "cannot create an OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                              " core-profile context with OSMesa (OSMesaCreateContextAttribs failed)");
  Context c;
  c.m_context = context;
  c.m_width = width;
  c.m_height = height;
  c.m_buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  if (!c.make_current())
    return core::error_at("", 0, 0,
                          "cannot make the OSMesa context current for a " + std::to_string(width) + "x" +
                              std::to_string(height) + " buffer (OSMesaMakeCurrent failed)");
  return c;
}

Context::Context(Context&& other) noexcept
    : m_context(std::exchange(other.m_context, nullptr)),
      m_buffer(std::move(other.m_buffer)),
      m_width(other.m_width),
      m_height(other.m_height) {}

Context& Context::operator=(Context&& other) noexcept {
  if (this != &other) {
    if (m_context) OSMesaDestroyContext(static_cast<OSMesaContext>(m_context));
    m_context = std::exchange(other.m_context, nullptr);
    m_buffer = std::move(other.m_buffer);
    m_width = other.m_width;
    m_height = other.m_height;
  }
  return *this;
}

Context::~Context() {
  if (m_context) OSMesaDestroyContext(static_cast<OSMesaContext>(m_context));
}

bool Context::make_current() {
  return OSMesaMakeCurrent(static_cast<OSMesaContext>(m_context), m_buffer.data(), GL_UNSIGNED_BYTE, m_width,
                           m_height) == GL_TRUE;
}

std::string Context::description() const {
  return gl_string(GL_VERSION) + ", " + gl_string(GL_RENDERER);
}

}  // namespace adam::render::detail
