# the worker farm: jobs in worker processes, robots evaluated in them (adam_farm, part of
# adam) or on MPI ranks (libadam_mpi.so, the only MPI user, which adam evolve opens under MPI)
add_library(adam_farm STATIC
  job_codec.cpp
  batch_jobs.cpp
  worker_pool.cpp
  process_pool.cpp
  mpi_launcher.cpp)
target_link_libraries(adam_farm PUBLIC adam_evo)

find_package(MPI REQUIRED COMPONENTS CXX)
add_library(adam_mpi_plugin MODULE
  mpi_plugin.cpp
  mpi_evaluator.cpp)
target_link_libraries(adam_mpi_plugin PRIVATE adam_farm MPI::MPI_CXX)
adam_plugin(adam_mpi_plugin adam_mpi)
