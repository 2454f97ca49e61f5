# envlight::color — OpenColorIO: envlight's own config, and the display transform on the
# CPU (OCIO's CPU processor) and on the GPU (OCIO's generated GLSL).
add_library(envlight_color STATIC
  src/color_config.cpp
  src/display_processor.cpp
  src/display_transform.cpp
  src/gpu_display_transform.cpp)
add_library(envlight::color ALIAS envlight_color)
target_include_directories(envlight_color PUBLIC include)
envlight_embed_files(envlight_color NAMESPACE envlight::color::embedded FILES
  config/envlight.ocio
  shaders/display.vert.glsl)
target_link_libraries(envlight_color
  PUBLIC envlight::core envlight::gl
  PRIVATE PkgConfig::OCIO envlight::warnings)
