cmake_minimum_required(VERSION 3.25)
project(envlight VERSION 0.1.0 DESCRIPTION "Environment lighting and anisotropic occlusion" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ENVLIGHT_WERROR "Treat warnings as errors (CI)" OFF)
option(ENVLIGHT_BUILD_TESTS "Build the test suite" ON)
option(ENVLIGHT_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(ENVLIGHT_BUILD_PYTHON "Build the Python module envlight (pybind11, docs/python.md)" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Warnings)
include(Dependencies)
include(EmbedFiles)
include(Sanitizers)

# Where the bundled data lives; the executables fall back to it when run from the build tree.
set(ENVLIGHT_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(sh)
add_subdirectory(gl)
add_subdirectory(color)
add_subdirectory(occlusion)
add_subdirectory(viewer)
add_subdirectory(cli)
if(ENVLIGHT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(Install)

# bench/: the `envlight bench` sweep library (always: the CLI registers the command) and,
# with ENVLIGHT_BUILD_BENCH, the Google Benchmark targets.
add_subdirectory(bench)
if(ENVLIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
