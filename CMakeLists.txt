cmake_minimum_required(VERSION 3.22)
project(adam VERSION 0.1.0 LANGUAGES CXX)

# [options]
option(ADAM_BUILD_TESTS "Build the test suite" ON)
option(ADAM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(ADAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ADAM_FUZZ "Also build the libFuzzer targets (clang; implies the sanitizers)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# [flags] one interface target carries the project's warning and determinism flags
add_library(adam_flags INTERFACE)
target_compile_options(adam_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wimplicit-fallthrough
  # results must not depend on whether the compiler fuses a*b+c
  -ffp-contract=off -fno-fast-math)
# GCC 12 reports false -Wrestrict overlaps inside std::string concatenation (GCC PR 105329)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(adam_flags INTERFACE -Wno-restrict)
endif()
if(ADAM_WARNINGS_AS_ERRORS)
  target_compile_options(adam_flags INTERFACE -Werror)
endif()
# [loading] the libraries go into adam and into the plugins it opens on first use
# (docs/architecture.md, "Loading"), so their code is position-independent; calls within a
# library bind directly, as in an executable. A program records only the shared libraries
# it calls, whatever its libraries' link interfaces name.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
target_compile_options(adam_flags INTERFACE -fno-semantic-interposition)
target_link_options(adam_flags INTERFACE -Wl,--as-needed)
if(ADAM_SANITIZE OR ADAM_FUZZ)
  target_compile_options(adam_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(adam_flags INTERFACE -fsanitize=address,undefined)
  # the sanitizers' instrumentation makes GCC 12 see uninitialised values in <regex> and
  # <functional> that are not there
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(adam_flags INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()
if(ADAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ADAM_FUZZ needs clang (CXX=clang++-14)")
  endif()
  # coverage feedback for libFuzzer; the same libraries then serve the sanitized tests
  target_compile_options(adam_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()

# [dependencies] all from Debian packages
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)

# [subsystems] one library each; arrows point one way (see tests/layering_test.cpp)
add_subdirectory(src)

if(ADAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ADAM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
