find_package(GTest REQUIRED)
include(GoogleTest)

# a test may take this long; the sanitizers make the longest ones (kill-and-resume runs
# of adam evolve) two to three times slower
if(ADAM_SANITIZE OR ADAM_FUZZ)
  set(ADAM_TEST_TIMEOUT 600)
else()
  set(ADAM_TEST_TIMEOUT 300)
endif()

# one test executable per subsystem; tests may include src/ internals (detail/)
function(adam_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE adam_flags GTest::gtest_main ${ADAM_TEST_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # the test code itself gains nothing from -O3 and compiles a quarter faster without it
  target_compile_options(${name} PRIVATE -O1)
  target_compile_definitions(${name} PRIVATE
    ADAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ADAM_BINARY="$<TARGET_FILE:adam>"
    ADAM_FAULTY_BINARY="$<TARGET_FILE:adam_with_faults>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ADAM_TEST_TIMEOUT} ${ADAM_TEST_PROPERTIES})
endfunction()

set(ADAM_TEST_LIBS adam_core)
adam_test(core_tests core/rng_test.cpp core/numbers_test.cpp core/math_test.cpp core/atomic_file_test.cpp
  core/xml_test.cpp core/command_io_test.cpp)

set(ADAM_TEST_LIBS adam_stats)
adam_test(stats_tests stats/mann_whitney_test.cpp stats/effect_size_test.cpp stats/bootstrap_test.cpp)

set(ADAM_TEST_LIBS adam_robot)
adam_test(robot_tests robot/module_test.cpp robot/assemble_test.cpp robot/validate_test.cpp
  robot/tree_edit_test.cpp)

set(ADAM_TEST_LIBS adam_script)
adam_test(script_tests script/parse_test.cpp script/print_test.cpp script/malformed_test.cpp
  script/roundtrip_test.cpp)

set(ADAM_TEST_LIBS adam_render)
adam_test(render_tests render/render_test.cpp render/errors_test.cpp render/camera_test.cpp render/meshes_test.cpp
  render/frame_test.cpp render/composite_test.cpp)

# the video tests read movies back with OpenCV and ffprobe
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc videoio)
set(ADAM_TEST_LIBS adam_video ${OpenCV_LIBS})
adam_test(video_tests video/png_test.cpp video/video_writer_test.cpp video/caption_test.cpp video/labels_test.cpp)
# its own executable: it replaces the fast-start copy (video/detail/faststart.cpp) at link time
adam_test(video_faststart_tests video/faststart_failure_test.cpp)

# the plugins beside the test executables, which open them as adam does (src/app/plugins.h)
get_property(ADAM_PLUGINS GLOBAL PROPERTY ADAM_PLUGINS)
set(ADAM_PLUGIN_LINKS "")
foreach(plugin IN LISTS ADAM_PLUGINS)
  list(APPEND ADAM_PLUGIN_LINKS COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:${plugin}>
       ${CMAKE_CURRENT_BINARY_DIR}/$<TARGET_FILE_NAME:${plugin}>)
endforeach()
add_custom_target(adam_test_plugins ALL ${ADAM_PLUGIN_LINKS} VERBATIM)
add_dependencies(adam_test_plugins ${ADAM_PLUGINS})

# `adam` whose evaluations fail on request, for the fault tests (app/adam_with_faults.cpp)
add_executable(adam_with_faults app/adam_with_faults.cpp)
target_link_libraries(adam_with_faults PRIVATE adam_app)
add_dependencies(adam_with_faults adam_test_plugins)

set(ADAM_TEST_LIBS adam_media adam_script ${OpenCV_LIBS})
adam_test(media_tests media/scene_test.cpp media/movie_test.cpp media/views_test.cpp media/race_test.cpp media/timelapse_test.cpp)

set(ADAM_TEST_LIBS adam_runs)
adam_test(runs_tests runs/config_test.cpp runs/saved_robots_test.cpp runs/experiment_test.cpp
  runs/summary_runs_test.cpp runs/sim_evaluator_test.cpp runs/trajectory_csv_test.cpp runs/baselines_test.cpp)

# the app tests read pictures back with video/png.h; their in-process commands open the
# plugins beside the test executable
set(ADAM_TEST_LIBS adam_app adam_media ${OpenCV_LIBS})
adam_test(app_tests app/cli_test.cpp app/examples_test.cpp app/simulate_test.cpp
  app/fuzz_replay_test.cpp fuzz/checks.cpp layering_test.cpp docs_test.cpp
  app/render_command_test.cpp app/evolve_test.cpp app/mpi_test.cpp app/faults_test.cpp app/hardening_test.cpp
  app/startup_test.cpp app/verify_test.cpp app/race_command_test.cpp app/movie_encoder_test.cpp)
add_dependencies(app_tests adam adam_with_faults adam_test_plugins)

set(ADAM_TEST_LIBS adam_sim adam_script)
adam_test(sim_tests sim/physics_test.cpp sim/episode_test.cpp sim/controller_test.cpp sim/settings_test.cpp
  sim/ode_messages_test.cpp sim/condition_test.cpp sim/verify_test.cpp sim/gait_test.cpp sim/recorder_test.cpp)
target_link_libraries(sim_tests PRIVATE PkgConfig::ODE)

# benchmarks: built with the tests, run by `make bench`, never by ctest; sanitizers
# would only measure themselves
if(NOT ADAM_SANITIZE AND NOT ADAM_FUZZ)
  find_package(benchmark REQUIRED)
  add_executable(bench_sim bench/sim_bench.cpp)
  target_link_libraries(bench_sim PRIVATE adam_flags adam_sim adam_script adam_runs PkgConfig::ODE benchmark::benchmark)
  target_compile_definitions(bench_sim PRIVATE ADAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(bench_physics bench/physics_study.cpp)
  target_link_libraries(bench_physics PRIVATE adam_flags adam_sim adam_script)
  add_executable(bench_scaling bench/scaling_bench.cpp)
  target_link_libraries(bench_scaling PRIVATE adam_flags adam_sim adam_evo benchmark::benchmark)
  target_include_directories(bench_scaling PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  add_executable(bench_render bench/render_bench.cpp)
  target_link_libraries(bench_render PRIVATE adam_flags adam_app adam_media benchmark::benchmark_main)
  target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(bench_render PRIVATE ADAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(bench_video_memory bench/video_memory.cpp)
  target_link_libraries(bench_video_memory PRIVATE adam_flags adam_video)
  add_executable(bench_verification bench/verification_bench.cpp)
  target_link_libraries(bench_verification PRIVATE adam_flags adam_farm adam_runs adam_script benchmark::benchmark)
  target_compile_definitions(bench_verification PRIVATE ADAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(bench_verification PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  add_executable(bench_mutation_steps bench/mutation_steps.cpp)
  target_link_libraries(bench_mutation_steps PRIVATE adam_flags adam_evo adam_runs adam_script)
  add_executable(bench_export bench/export_bench.cpp)
  target_link_libraries(bench_export PRIVATE adam_flags adam_interop adam_evo benchmark::benchmark)
endif()

set(ADAM_TEST_LIBS adam_evo)
adam_test(evo_tests evo/config_test.cpp evo/random_robot_test.cpp evo/mutation_test.cpp
  evo/crossover_test.cpp evo/selection_test.cpp evo/offspring_test.cpp evo/evolution_test.cpp
  evo/checkpoint_test.cpp evo/placement_test.cpp)

set(ADAM_TEST_LIBS adam_farm)
adam_test(farm_tests farm/process_pool_test.cpp farm/worker_pool_test.cpp)

# the report's pages and plots are read back with libxml2's XML parser, the replay page
# in headless Chromium (support/chromium.h needs OpenCV's headers)
find_package(LibXml2 REQUIRED)
set(ADAM_TEST_LIBS adam_report LibXml2::LibXml2 ${OpenCV_LIBS})
adam_test(report_tests report/ticks_test.cpp report/format_test.cpp report/lineage_test.cpp report/plot_test.cpp
  report/page_test.cpp report/summary_test.cpp report/replay_test.cpp report/dossier_plots_test.cpp
  report/replay_browser_test.cpp)

# `adam report` on a real run, made once by the report_run fixture: a small evolution
# whose last step writes the report; the browser tests open it in headless Chromium
set(ADAM_REPORT_RUN ${CMAKE_CURRENT_BINARY_DIR}/report_run)
add_test(NAME report_run_setup
  COMMAND sh -c "rm -rf \"$1\" && \"$2\" evolve \"$3\" --out \"$1\" -q > \"$1.log\" 2>&1"
          sh ${ADAM_REPORT_RUN} $<TARGET_FILE:adam> ${PROJECT_SOURCE_DIR}/tests/data/report_run.toml)
set_tests_properties(report_run_setup PROPERTIES FIXTURES_SETUP report_run TIMEOUT 900)
set(ADAM_TEST_LIBS adam_app adam_media LibXml2::LibXml2 ${OpenCV_LIBS})
set(ADAM_TEST_PROPERTIES FIXTURES_REQUIRED report_run)
adam_test(report_command_tests app/report_command_test.cpp app/report_browser_test.cpp app/inspect_test.cpp)
unset(ADAM_TEST_PROPERTIES)
target_compile_definitions(report_command_tests PRIVATE ADAM_REPORT_RUN="${ADAM_REPORT_RUN}")
add_dependencies(report_command_tests adam adam_test_plugins)

# `adam experiment` and `adam summary` as the user runs them, the summary in headless Chromium
set(ADAM_TEST_LIBS adam_app adam_media LibXml2::LibXml2 ${OpenCV_LIBS})
adam_test(experiment_tests app/experiment_test.cpp app/summary_browser_test.cpp)
add_dependencies(experiment_tests adam adam_test_plugins)

# the exporters' files are read back by the tools they are for: MuJoCo loads the MJCF,
# check_urdf the URDF, libxml2 both; Debian's MuJoCo config also names qhull's headers,
# which MuJoCo's own headers never include, so only the folders that exist are kept
find_package(mujoco 2.2 QUIET)
if(mujoco_FOUND)
  get_target_property(ADAM_MUJOCO_INCLUDES mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(ADAM_MUJOCO_KEPT "")
  foreach(dir IN LISTS ADAM_MUJOCO_INCLUDES)
    if(EXISTS "${dir}")
      list(APPEND ADAM_MUJOCO_KEPT "${dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${ADAM_MUJOCO_KEPT}")
  set(ADAM_TEST_LIBS adam_interop adam_app mujoco::mujoco LibXml2::LibXml2 ${OpenCV_LIBS})
  adam_test(interop_tests interop/rigid_bodies_test.cpp interop/servo_test.cpp interop/mjcf_test.cpp
    interop/urdf_test.cpp interop/formats_test.cpp interop/export_command_test.cpp interop/mujoco_gait_test.cpp)
  target_link_libraries(interop_tests PRIVATE PkgConfig::ODE)
  if(NOT ADAM_SANITIZE AND NOT ADAM_FUZZ)
    # the same gaits in MuJoCo and in Adam (tests/bench/mujoco_crosscheck.sh runs it)
    add_executable(bench_mujoco_crosscheck bench/mujoco_crosscheck.cpp)
    target_link_libraries(bench_mujoco_crosscheck PRIVATE adam_flags adam_interop adam_runs mujoco::mujoco)
    target_include_directories(bench_mujoco_crosscheck PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  endif()
else()
  # make test installs libmujoco-dev; a build without it says so instead of skipping
  add_test(NAME interop_tests_need_mujoco
    COMMAND sh -c "echo 'the interop tests need MuJoCo: install libmujoco-dev (make test-deps)' >&2; exit 1")
endif()
