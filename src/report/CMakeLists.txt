# the report of a run: SVG plots, the page (Mustache templates compiled in), and the
# builder that films the best robot and writes the report's folder; the summary of an
# experiment: its statistics, plots, page and builder; the robot dossier's replay page and
# gait and joint plots
add_library(adam_report STATIC
  svg.cpp
  ticks.cpp
  line_chart.cpp
  path_plot.cpp
  run_plots.cpp
  lineage.cpp
  format.cpp
  page.cpp
  detail/page_data.cpp
  templates.cpp
  dossier.cpp
  dossier_page.cpp
  dossier_subject.cpp
  dossier_workers.cpp
  fame_films.cpp
  timelapse_film.cpp
  stage.cpp
  builder.cpp
  box_plot.cpp
  summary_plots.cpp
  summary_page.cpp
  summary_builder.cpp
  replay.cpp
  gait_diagram.cpp
  joint_traces.cpp)
target_link_libraries(adam_report PUBLIC adam_runs adam_media adam_stats)
adam_embed_text(adam_report ${CMAKE_CURRENT_BINARY_DIR}/templates_embedded.cpp report/templates.h
  adam::report::embedded_templates
  ${PROJECT_SOURCE_DIR}/templates/report.html ${PROJECT_SOURCE_DIR}/templates/summary.html
  ${PROJECT_SOURCE_DIR}/templates/dossier.html
  ${PROJECT_SOURCE_DIR}/templates/page_head.html ${PROJECT_SOURCE_DIR}/templates/headline_list.html
  ${PROJECT_SOURCE_DIR}/templates/style.css ${PROJECT_SOURCE_DIR}/templates/replay.html
  ${PROJECT_SOURCE_DIR}/templates/replay.js)

# three.js for the replay page (Debian's libjs-three, r111, whose plain-script
# examples/js/ work from file://); 850 kB in one literal, more than clang's -pedantic allows
set(ADAM_THREE_DIR /usr/share/javascript/three CACHE PATH "where libjs-three keeps three.js")
set(ADAM_THREE_FILES ${ADAM_THREE_DIR}/build/three.min.js ${ADAM_THREE_DIR}/examples/js/controls/OrbitControls.js)
foreach(file IN LISTS ADAM_THREE_FILES)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${file} is missing: install libjs-three (make deps)")
  endif()
endforeach()
adam_embed_text(adam_report ${CMAKE_CURRENT_BINARY_DIR}/three_embedded.cpp report/templates.h
  adam::report::embedded_libraries ${ADAM_THREE_FILES})
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/three_embedded.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-overlength-strings;-O0")

# libadam_media.so: the media pipeline and the report, for the commands that draw, film and
# report; its table is media_library.h
add_library(adam_media_plugin MODULE media_library.cpp)
target_link_libraries(adam_media_plugin PRIVATE adam_report adam_media)
adam_plugin(adam_media_plugin adam_media)
