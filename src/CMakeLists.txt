# one library per subsystem, in the order of their dependencies (see DESIGN.md and
# tests/layering_test.cpp); text files the binary carries are embedded at build time
include(${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake)

add_subdirectory(core)
add_subdirectory(robot)
add_subdirectory(script)
add_subdirectory(sim)
# sim's rigid bodies as plain data (no ODE), which the exporters build on
target_sources(adam_sim PRIVATE sim/rigid_bodies.cpp)
add_subdirectory(evo)
add_subdirectory(render)
add_subdirectory(video)
add_subdirectory(report)
add_subdirectory(interop)
add_subdirectory(app)
