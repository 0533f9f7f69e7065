# run data + templates -> the HTML report and its SVG plots; no file I/O
add_library(adam_report STATIC
  svg.cpp
  ticks.cpp
  line_chart.cpp
  path_plot.cpp
  run_plots.cpp
  lineage.cpp
  format.cpp
  page.cpp)
target_link_libraries(adam_report PUBLIC adam_evo adam_sim)
