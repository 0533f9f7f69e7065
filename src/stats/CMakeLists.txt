# the statistics of experiments: rank tests, effect sizes, bootstrap intervals and the
# descriptive numbers of samples; distributions from Boost.Math
add_library(adam_stats STATIC
  describe.cpp
  rank_test.cpp
  effect_size.cpp
  bootstrap.cpp)
find_package(Boost 1.74 REQUIRED CONFIG)
target_link_libraries(adam_stats PUBLIC adam_core PRIVATE Boost::headers)
