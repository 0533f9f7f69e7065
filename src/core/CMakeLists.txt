add_library(adam_core STATIC
  diagnostic.cpp
  math.cpp
  numbers.cpp
  rng.cpp
  atomic_file.cpp
  bytes.cpp
  machine.cpp
  files.cpp
  version.cpp
  interrupt.cpp
  interrupt_guard.cpp
  outputs.cpp
  image_size.cpp
  progress.cpp
  xml.cpp
  text.cpp
  plugin.cpp)
target_include_directories(adam_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(adam_core PUBLIC adam_flags Eigen3::Eigen ${CMAKE_DL_LIBS})
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS ADAM_VERSION="${PROJECT_VERSION}")
