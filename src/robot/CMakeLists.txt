add_library(adam_robot STATIC
  module.cpp
  robot.cpp
  assemble.cpp
  intersect.cpp
  validate.cpp
  stats.cpp
  codec.cpp
  module_rows.cpp)
target_link_libraries(adam_robot PUBLIC adam_core)
