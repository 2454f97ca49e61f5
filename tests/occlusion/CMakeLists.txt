envlight_test(occlusion_tests SOURCES directions_test.cpp disks_test.cpp gpu_occlusion_test.cpp mesh_io_test.cpp ray_reference_test.cpp ray_shading_test.cpp scenes_test.cpp LIBS envlight::occlusion)
