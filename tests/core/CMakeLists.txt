envlight_test(core_tests SOURCES atomic_file_test.cpp cubemap_test.cpp exr_file_test.cpp image_io_test.cpp
  latlong_test.cpp LIBS envlight::core OpenEXR::OpenEXR)
