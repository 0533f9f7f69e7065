# the command-line front end; a library so that tests can drive the commands in-process.
# It holds no media and no MPI: those are plugins opened on first use (plugins.h). The
# camera names come from render's camera.cpp, plain math: a program takes from a static
# library only the objects it uses, and --as-needed leaves OSMesa out of adam.
add_library(adam_app STATIC
  cli.cpp
  cli_options.cpp
  cmd_check.cpp
  cmd_fmt.cpp
  cmd_simulate.cpp
  cmd_verify.cpp
  cmd_evolve.cpp
  cmd_render.cpp
  cmd_race.cpp
  cmd_inspect.cpp
  cmd_report.cpp
  cmd_export.cpp
  cmd_experiment.cpp
  cmd_summary.cpp
  plugins.cpp)
target_link_libraries(adam_app PUBLIC adam_farm adam_runs adam_interop adam_render CLI11::CLI11 ${CMAKE_DL_LIBS})

add_executable(adam main.cpp)
target_link_libraries(adam PRIVATE adam_app)
set_target_properties(adam PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# building adam builds what it opens
add_dependencies(adam adam_media_plugin adam_mpi_plugin)
