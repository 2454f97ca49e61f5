# envlight::core — the error type, images and their I/O, the lat-long convention.
configure_file(src/version.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/version.cpp" @ONLY)
add_library(envlight_core STATIC
  src/atomic_file.cpp
  src/cubemap.cpp
  src/cubemap_io.cpp
  src/data_paths.cpp
  src/image_io.cpp
  src/latlong.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/version.cpp")
add_library(envlight::core ALIAS envlight_core)
# Installed headers: cmake/Install.cmake.
target_include_directories(envlight_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(envlight_core
  PUBLIC glm::glm
  PRIVATE PkgConfig::OIIO $<BUILD_INTERFACE:envlight::warnings>)
target_compile_definitions(envlight_core PRIVATE ENVLIGHT_DATA_DIR="${ENVLIGHT_DATA_DIR}")
