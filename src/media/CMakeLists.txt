# the media pipeline: robots and recorded episodes turned into scenes, movies and stills
add_library(adam_media STATIC
  scene.cpp
  movie.cpp
  still.cpp
  film.cpp
  views.cpp
  race.cpp
  timelapse.cpp
  detail/frames.cpp
  detail/stills.cpp
  detail/movie_run.cpp
  shader_files.cpp)
target_link_libraries(adam_media PUBLIC adam_sim adam_render adam_video)
