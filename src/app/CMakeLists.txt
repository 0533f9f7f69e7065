# the command-line front end; a library so that tests can drive the commands in-process
add_library(adam_app STATIC
  cli.cpp
  cli_options.cpp
  cmd_check.cpp
  cmd_fmt.cpp
  cmd_simulate.cpp
  cmd_evolve.cpp
  cmd_render.cpp
  cmd_report.cpp
  cmd_export.cpp
  cmd_experiment.cpp
  cmd_summary.cpp
  evaluation.cpp
  image_size.cpp
  interrupt.cpp
  progress.cpp)
target_link_libraries(adam_app PUBLIC adam_farm adam_report adam_interop CLI11::CLI11)

add_executable(adam main.cpp)
target_link_libraries(adam PRIVATE adam_app)
set_target_properties(adam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
