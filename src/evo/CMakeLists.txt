# the genetic algorithm: genome operators, selection, the run loop, evaluators, checkpoints
add_library(adam_evo STATIC
  config.cpp
  random_robot.cpp
  mutation.cpp
  crossover.cpp
  placement.cpp
  selection.cpp
  individual.cpp
  evaluator.cpp
  bytes.cpp
  robot_codec.cpp
  job_codec.cpp
  process_pool.cpp
  mpi_evaluator.cpp
  offspring.cpp
  run_log.cpp
  evolution.cpp
  checkpoint.cpp)
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(adam_evo PUBLIC adam_robot PRIVATE MPI::MPI_CXX)
