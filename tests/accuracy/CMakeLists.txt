# AO accuracy against the Embree reference per scene (`ctest -L accuracy`); the bounds are
# in accuracy_bounds.h.
envlight_test(accuracy_tests SOURCES accuracy_test.cpp LABELS accuracy LIBS envlight::occlusion envlight::core)
