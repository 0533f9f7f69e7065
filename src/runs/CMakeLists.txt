# runs on disk and the files Adam reads and writes: config files (TOML), run folders and
# their records (JSON, CSV), runs in progress, experiments and their folders and summary
# tables, saved robots, trajectories, and the baselines compiled in
add_library(adam_runs STATIC
  detail/config_reader.cpp
  config.cpp
  run_files.cpp
  run_record.cpp
  run_folder.cpp
  run_lock.cpp
  run_session.cpp
  experiment.cpp
  experiment_folder.cpp
  experiment_runner.cpp
  summary_runs.cpp
  saved_robots.cpp
  baselines.cpp
  sim_evaluator.cpp
  trajectory_csv.cpp
  episode_json.cpp
  verification_json.cpp
  evaluation_farm.cpp
  robot_file.cpp)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(adam_runs PUBLIC adam_script adam_sim adam_evo adam_farm
  PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
adam_embed_text(adam_runs ${CMAKE_CURRENT_BINARY_DIR}/baselines_embedded.cpp runs/baselines.h
  adam::runs::embedded_baselines
  ${PROJECT_SOURCE_DIR}/examples/caterpillar.adam ${PROJECT_SOURCE_DIR}/examples/quadruped.adam)
