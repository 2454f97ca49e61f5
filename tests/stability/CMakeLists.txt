# Stability where the methods fail (issue: speed against accuracy).
envlight_test(stability_tests SOURCES sh_stability_test.cpp disk_stability_test.cpp temporal_stability_test.cpp auto_quality_test.cpp
  LIBS envlight::occlusion envlight::sh envlight::core)
