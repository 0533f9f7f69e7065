# one library per subsystem, in the order of their dependencies (see docs/architecture.md and
# tests/layering_test.cpp); text files the binary carries are embedded at build time
include(${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake)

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
