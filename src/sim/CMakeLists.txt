find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET GLOBAL ode)

# the only library that includes ODE
add_library(adam_sim STATIC
  settings.cpp
  condition.cpp
  controller.cpp
  rigid_bodies.cpp
  episode.cpp
  gait.cpp
  verify.cpp
  detail/body_plan.cpp
  detail/ode_setup.cpp
  detail/world.cpp)
target_link_libraries(adam_sim PUBLIC adam_robot PRIVATE PkgConfig::ODE)
