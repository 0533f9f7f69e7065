#pragma once
// An OSMesa context with a core profile, rendering into memory of the process (no
// display, no GPU).

#include <string>
#include <vector>

#include "core/result.h"

namespace adam::render::detail {

class Context {
 public:
  /// A core-profile context of at least version major.minor, current on this thread,
  /// with a default framebuffer of width x height RGBA pixels.
  static core::Result<Context> create(int major, int minor, int width, int height);

  Context(Context&& other) noexcept;
  Context& operator=(Context&& other) noexcept;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  ~Context();

  /// Makes the context current on this thread; false if OSMesa refuses.
  bool make_current();

  /// "4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string description() const;

 private:
  Context() = default;

  void* m_context = nullptr;  // OSMesaContext, kept opaque so GL stays out of this header
  std::vector<unsigned char> m_buffer;
  int m_width = 0;
  int m_height = 0;
};

}  // namespace adam::render::detail
