# robots for other simulators: MJCF and URDF text (no file I/O, no XML library)
add_library(adam_interop STATIC
  detail/xml_writer.cpp
  body_tree.cpp
  servo.cpp
  mjcf.cpp
  urdf.cpp
  formats.cpp)
target_link_libraries(adam_interop PUBLIC adam_sim adam_robot adam_core)
