envlight_test(bench_tests
  SOURCES bench_csv_test.cpp bench_front_test.cpp bench_report_test.cpp bench_charts_agreement_test.cpp bench_command_test.cpp
  LIBS envlight::bench envlight::occlusion)
add_dependencies(bench_tests envlight)
