# the only OpenGL user: OSMesa (never libGL, see PLATFORM.md), shaders embedded at build time
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)

file(GLOB ADAM_SHADER_FILES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/shaders/*.vert
  ${PROJECT_SOURCE_DIR}/shaders/*.frag
  ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
list(SORT ADAM_SHADER_FILES)
string(REPLACE ";" "|" shader_arg "${ADAM_SHADER_FILES}")
set(builtin_shaders_cpp ${CMAKE_CURRENT_BINARY_DIR}/builtin_shaders.cpp)
add_custom_command(
  OUTPUT ${builtin_shaders_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${builtin_shaders_cpp} "-DSHADERS=${shader_arg}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${ADAM_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders/ into the renderer"
  VERBATIM)

add_library(adam_render STATIC
  camera.cpp
  renderer.cpp
  shaders.cpp
  detail/context.cpp
  detail/frame.cpp
  detail/meshes.cpp
  detail/program.cpp
  ${builtin_shaders_cpp})
target_link_libraries(adam_render PUBLIC adam_core PRIVATE PkgConfig::OSMESA)
