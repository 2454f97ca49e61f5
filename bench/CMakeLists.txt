# The `envlight bench` sweep (bench/sweep/): the jobs, results.csv both ways, the fronts
# and knees (fronts.csv), report.md and the run; `cli/` only registers the command.
add_library(envlight_bench_sweep STATIC
  sweep/findings.cpp
  sweep/front.cpp
  sweep/fronts_file.cpp
  sweep/occlusion.cpp
  sweep/occlusion_scene.cpp
  sweep/report.cpp
  sweep/report_occlusion.cpp
  sweep/results.cpp
  sweep/run.cpp
  sweep/scaling.cpp
  sweep/sh.cpp)
add_library(envlight::bench_sweep ALIAS envlight_bench_sweep)
target_include_directories(envlight_bench_sweep PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(envlight_bench_sweep
  PUBLIC envlight::gl envlight::core
  PRIVATE envlight_cli_environment envlight::occlusion envlight::sh TBB::tbb envlight::warnings)

if(ENVLIGHT_BUILD_BENCH)
  add_executable(envlight-bench
    occlusion_bench.cpp
    sh_projection_bench.cpp)
  target_link_libraries(envlight-bench PRIVATE envlight::occlusion envlight::sh envlight::core benchmark::benchmark_main
    envlight::warnings)
endif()
