# the worker farm: robots evaluated in worker processes or on MPI ranks (the only MPI user)
add_library(adam_farm STATIC
  job_codec.cpp
  process_pool.cpp
  mpi_evaluator.cpp)
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(adam_farm PUBLIC adam_evo PRIVATE MPI::MPI_CXX)
