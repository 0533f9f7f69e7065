# the command-line front end; a library so that tests can drive the commands in-process
add_library(adam_app STATIC
  files.cpp
  cmd_check.cpp
  cmd_fmt.cpp
  cmd_simulate.cpp
  cmd_evolve.cpp
  cmd_render.cpp
  cmd_report.cpp
  cmd_export.cpp
  baselines.cpp
  cli_options.cpp
  image_size.cpp
  interrupt.cpp
  movie.cpp
  progress.cpp
  report_files.cpp
  report_media.cpp
  report_templates.cpp
  run_folder.cpp
  scene.cpp
  shader_files.cpp
  sim_evaluator.cpp
  still.cpp
  config.cpp
  trajectory_csv.cpp
  cli.cpp)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(adam_app PUBLIC adam_script adam_sim adam_evo adam_render adam_video adam_report adam_interop CLI11::CLI11
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(adam_app PRIVATE ADAM_VERSION="${PROJECT_VERSION}")
adam_embed_text(adam_app ${CMAKE_CURRENT_BINARY_DIR}/baselines_embedded.cpp app/baselines.h
  adam::app::embedded_baselines
  ${PROJECT_SOURCE_DIR}/examples/caterpillar.adam ${PROJECT_SOURCE_DIR}/examples/quadruped.adam)
adam_embed_text(adam_app ${CMAKE_CURRENT_BINARY_DIR}/templates_embedded.cpp app/report_templates.h
  adam::app::embedded_templates
  ${PROJECT_SOURCE_DIR}/templates/report.html ${PROJECT_SOURCE_DIR}/templates/style.css)

add_executable(adam main.cpp)
target_link_libraries(adam PRIVATE adam_app)
set_target_properties(adam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
