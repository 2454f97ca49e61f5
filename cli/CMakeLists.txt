# The environment-map input policy of the commands (read, non-finite pixels an error,
# negative pixels clamped and reported), a library so the bench sweep loads maps the same way.
add_library(envlight_cli_environment STATIC environment_input.cpp)
target_include_directories(envlight_cli_environment PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(envlight_cli_environment PUBLIC envlight::core PRIVATE envlight::sh envlight::warnings)

add_executable(envlight
  bake_batch.cpp
  bake_choice.cpp
  bake_command.cpp
  bake_outputs.cpp
  bench_command.cpp
  lighting_input.cpp
  mesh_input.cpp
  info_command.cpp
  main.cpp
  occlusion_command.cpp occlusion_gpu.cpp
  render_command.cpp
  render_frames.cpp
  render_turntable.cpp
  render_output.cpp
  sh_command.cpp)
target_link_libraries(envlight PRIVATE
  envlight::bench_sweep envlight_cli_environment envlight::viewer envlight::color envlight::occlusion envlight::sh
  envlight::gl envlight::core
  CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::OCIO embree assimp::assimp TBB::tbb
  envlight::warnings)
