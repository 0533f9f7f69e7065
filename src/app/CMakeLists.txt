# the command-line front end; a library so that tests can drive the commands in-process
add_library(adam_app STATIC
  files.cpp
  cmd_check.cpp
  cmd_fmt.cpp
  cmd_render.cpp
  cli_options.cpp
  image_size.cpp
  movie.cpp
  scene.cpp
  shader_files.cpp
  still.cpp
  cli.cpp)
target_link_libraries(adam_app PUBLIC adam_script adam_render adam_video CLI11::CLI11)
target_compile_definitions(adam_app PRIVATE ADAM_VERSION="${PROJECT_VERSION}")

add_executable(adam main.cpp)
target_link_libraries(adam PRIVATE adam_app)
set_target_properties(adam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
