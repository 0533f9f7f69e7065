# the only OpenGL user: OSMesa (never libGL, see docs/platform.md), shaders embedded at build time
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)

file(GLOB ADAM_SHADER_FILES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/shaders/*.vert
  ${PROJECT_SOURCE_DIR}/shaders/*.frag
  ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
list(SORT ADAM_SHADER_FILES)

add_library(adam_render STATIC
  camera.cpp
  renderer.cpp
  shaders.cpp
  detail/composite.cpp
  detail/context.cpp
  detail/frame.cpp
  detail/meshes.cpp
  detail/program.cpp)
target_link_libraries(adam_render PUBLIC adam_core PRIVATE PkgConfig::OSMESA)
adam_embed_text(adam_render ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp render/detail/embedded_shaders.h
  adam::render::detail::embedded_shaders ${ADAM_SHADER_FILES})
