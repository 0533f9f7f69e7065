# the genetic algorithm on robot trees: genome operators, selection, the run loop and its
# checkpoints; evaluation is behind evo::Evaluator (the worker farm is src/farm)
add_library(adam_evo STATIC
  config.cpp
  random_robot.cpp
  selection.cpp
  individual.cpp
  evaluator.cpp
  run_log.cpp
  evolution.cpp
  detail/mutation.cpp
  detail/crossover.cpp
  detail/placement.cpp
  detail/offspring.cpp
  detail/checkpoint.cpp)
target_link_libraries(adam_evo PUBLIC adam_robot)
