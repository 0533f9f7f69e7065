# the report of a run: SVG plots, the page (Mustache templates compiled in), and the
# builder that films the best robot and writes the report's folder; the summary of an
# experiment: its statistics, plots, page and builder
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
  stage.cpp
  builder.cpp
  box_plot.cpp
  summary_plots.cpp
  summary_page.cpp
  summary_builder.cpp)
target_link_libraries(adam_report PUBLIC adam_runs adam_media adam_stats)
adam_embed_text(adam_report ${CMAKE_CURRENT_BINARY_DIR}/templates_embedded.cpp report/templates.h
  adam::report::embedded_templates
  ${PROJECT_SOURCE_DIR}/templates/report.html ${PROJECT_SOURCE_DIR}/templates/summary.html
  ${PROJECT_SOURCE_DIR}/templates/style.css)
