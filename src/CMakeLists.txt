# one library per subsystem, in the order of their dependencies (see docs/architecture.md and
# tests/layering_test.cpp); text files the binary carries are embedded at build time
include(${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake)

# adam_plugin(<target> <name>): the shared library lib<name>.so that adam opens with dlopen
# on first use (app/plugins.h), built beside adam. It carries its own copy of the static
# libraries it links and exports only its entry point, so nothing in it can bind to adam's
# copies or to another plugin's. ADAM_PLUGINS lists them for the tests, whose executables
# find them beside themselves as adam does.
function(adam_plugin target name)
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${target} PRIVATE -Wl,--exclude-libs,ALL)
  # every symbol resolved at build time; the sanitizers' runtime is the executable's
  if(NOT ADAM_SANITIZE AND NOT ADAM_FUZZ)
    target_link_options(${target} PRIVATE -Wl,-z,defs)
  endif()
  set_property(GLOBAL APPEND PROPERTY ADAM_PLUGINS ${target})
endfunction()

add_subdirectory(core)
add_subdirectory(stats)
add_subdirectory(robot)
add_subdirectory(script)
add_subdirectory(sim)
add_subdirectory(evo)
add_subdirectory(farm)
add_subdirectory(render)
add_subdirectory(video)
add_subdirectory(media)
add_subdirectory(runs)
add_subdirectory(interop)
add_subdirectory(report)
add_subdirectory(app)
