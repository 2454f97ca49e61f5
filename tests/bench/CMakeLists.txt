envlight_test(bench_tests
  SOURCES bench_csv_test.cpp bench_front_test.cpp bench_fronts_file_test.cpp bench_report_test.cpp bench_command_test.cpp
  LIBS envlight::bench_sweep envlight::occlusion)
add_dependencies(bench_tests envlight)
