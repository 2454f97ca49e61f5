# envlight::gl — contexts (EGL headless; the GLFW one lives in viewer/app), RAII GL
# objects, program linking.
add_library(envlight_gl STATIC
  src/context_info.cpp
  src/egl_context.cpp
  src/program.cpp)
add_library(envlight::gl ALIAS envlight_gl)
# Installed headers: cmake/Install.cmake.
target_include_directories(envlight_gl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(envlight_gl
  PUBLIC envlight::core PkgConfig::EPOXY
  PRIVATE PkgConfig::EGL $<BUILD_INTERFACE:envlight::warnings>)
