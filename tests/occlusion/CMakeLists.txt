envlight_test(occlusion_tests SOURCES animation_test.cpp skin_test.cpp cube_lighting_test.cpp near_field_test.cpp combine_test.cpp gpu_frame_pipeline_test.cpp gpu_kernel_conformance_test.cpp gpu_relighting_test.cpp gpu_shading_test.cpp directions_test.cpp disks_test.cpp disk_tree_test.cpp kernel_test.cpp occlusion_test.cpp gpu_occlusion_test.cpp mesh_io_test.cpp isolated_call_test.cpp ray_reference_test.cpp ray_shading_test.cpp scenes_test.cpp union_kernel_test.cpp gpu_union_test.cpp relight_test.cpp ground_test.cpp polygon_light_shading_test.cpp LIBS envlight::occlusion)
# The union kernel's private header and its shared GLSL source (union_kernel_test.cpp).
target_include_directories(occlusion_tests PRIVATE "${PROJECT_SOURCE_DIR}/occlusion/src" "${PROJECT_SOURCE_DIR}/occlusion/shaders")
# The kernel conformance probe: a test shader including the library's kernel.glsl, resolved
# by the library's private gpu_layout.h (and its embedded shaders' header).
envlight_embed_files(occlusion_tests NAMESPACE envlight::test_shaders FILES gpu_kernel_probe.comp.glsl)
target_include_directories(occlusion_tests PRIVATE "$<TARGET_PROPERTY:envlight_occlusion,BINARY_DIR>/embedded")
