# the only OpenCV, libavformat and libpng user: movies through OpenCV's GStreamer or FFmpeg
# backend (and libavformat to put an MP4's index first), stills through libpng
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc videoio)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavformat libavcodec libavutil)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

add_library(adam_video STATIC
  caption.cpp
  detail/faststart.cpp
  png.cpp
  tile.cpp
  video_writer.cpp)
target_link_libraries(adam_video PUBLIC adam_core PRIVATE ${OpenCV_LIBS} PkgConfig::LIBAV PNG::PNG Threads::Threads)
target_include_directories(adam_video SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
