# envlight::sh — spherical harmonics: basis, projection, convolution. No GL, no meshes.
add_library(envlight_sh STATIC
  src/accuracy.cpp
  src/basis.cpp
  src/coefficients.cpp
  src/extract.cpp
  src/group_sources.cpp
  src/hygiene.cpp
  src/irradiance_reference.cpp
  src/lights.cpp
  src/lights_json.cpp
  src/quadrature.cpp
  src/sh_json.cpp
  src/rotation.cpp
  src/source_fit.cpp
  src/sphere_minimum.cpp
  src/window.cpp
  src/cubemap_projection.cpp
  src/dering.cpp
  src/dering_least_change.cpp
  src/polygon_light.cpp
  src/project.cpp
  src/quality.cpp)
add_library(envlight::sh ALIAS envlight_sh)
# Installed headers: cmake/Install.cmake.
target_include_directories(envlight_sh PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(envlight_sh
  PUBLIC envlight::core glm::glm
  PRIVATE TBB::tbb nlohmann_json::nlohmann_json $<BUILD_INTERFACE:envlight::warnings>)
