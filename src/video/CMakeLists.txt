# the only OpenCV and libpng user: movies through OpenCV's FFmpeg backend, stills through libpng
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc videoio)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

add_library(adam_video STATIC
  caption.cpp
  png.cpp
  video_writer.cpp)
target_link_libraries(adam_video PUBLIC adam_core PRIVATE ${OpenCV_LIBS} PNG::PNG Threads::Threads)
target_include_directories(adam_video SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
