# The pure part of `envlight bench` (results.csv both ways, fronts, knee, report.md), a
# library so tests/bench can check it without running a sweep.
add_library(envlight_bench STATIC bench_front.cpp bench_report.cpp bench_report_occlusion.cpp bench_results.cpp)
add_library(envlight::bench ALIAS envlight_bench)
target_link_libraries(envlight_bench PUBLIC envlight::core PRIVATE envlight::warnings)

add_executable(envlight
  bake_command.cpp
  bake_outputs.cpp
  bench_command.cpp bench_occlusion.cpp bench_occlusion_scene.cpp bench_scaling.cpp bench_sh.cpp
  environment_input.cpp
  text_file.cpp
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
  envlight::bench envlight::viewer envlight::color envlight::occlusion envlight::sh envlight::gl envlight::core
  CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::OIIO PkgConfig::OCIO embree assimp::assimp TBB::tbb
  envlight::warnings)
