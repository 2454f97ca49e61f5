envlight_test(color_tests SOURCES color_config_test.cpp display_transform_test.cpp LIBS envlight::color)
