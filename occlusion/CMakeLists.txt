# envlight::occlusion — meshes, (later) disks, the disk tree and anisotropic occlusion.
add_library(envlight_occlusion STATIC
  src/animation.cpp
  src/frame_topology.cpp
  src/gpu_frame_pipeline.cpp
  src/auto_quality.cpp
  src/directions.cpp
  src/disk_regions.cpp
  src/disk_tree.cpp
  src/gpu_occlusion.cpp
  src/gpu_occlusion_pass.cpp
  src/light_cone.cpp
  src/occlusion.cpp
  src/disks.cpp
  src/ground.cpp
  src/ray_reference.cpp
  src/ray_shading.cpp
  src/mesh.cpp
  src/isolated_call.cpp
  src/mesh_io.cpp
  src/reader_guards.cpp
  src/imported_mesh.cpp
  src/mesh_shading.cpp
  src/skin.cpp
  src/skin_import.cpp
  src/scenes.cpp
  src/shading.cpp
  src/sub_cells.cpp
  src/sub_directions.cpp
  src/union_occlusion.cpp)
add_library(envlight::occlusion ALIAS envlight_occlusion)
# Installed headers: cmake/Install.cmake.
target_include_directories(envlight_occlusion PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# union_coverage.glsl is C++ too (union_kernel.h): one source for the CPU and the GPU.
target_include_directories(envlight_occlusion PRIVATE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/shaders>)
target_link_libraries(envlight_occlusion
  PUBLIC envlight::core envlight::sh envlight::gl glm::glm
  PRIVATE assimp::assimp embree TBB::tbb nlohmann_json::nlohmann_json
          $<BUILD_INTERFACE:envlight::warnings>)
# The union kernel's loops over sub-directions (union_kernel.h) clamp and take minima; under
# the default -ftrapping-math GCC will not if-convert a float comparison that could raise
# an exception, and leaves every such loop scalar ("control flow in loop"). The library
# never reads the floating-point exception flags, so letting comparisons be speculated
# changes no result, and the loops vectorise. Likewise -fno-math-errno: a square root that
# may set errno is a call behind a branch, which kept the batched quad set-up (viewQuads)
# scalar; the library never reads errno after a math function.
target_compile_options(envlight_occlusion
  PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-trapping-math -fno-math-errno>)
envlight_embed_files(envlight_occlusion NAMESPACE envlight::shaders FILES
  shaders/occlusion.comp.glsl
  shaders/occlusion_union.comp.glsl
  shaders/union_coverage.glsl
  shaders/deform.comp.glsl
  shaders/skin.comp.glsl
  shaders/disks.comp.glsl
  shaders/refit.comp.glsl
  shaders/node_ao.comp.glsl
  shaders/depth.vert.glsl
  shaders/depth.frag.glsl
  shaders/cull.comp.glsl
  shaders/shade.comp.glsl
  shaders/scatter.comp.glsl
  shaders/light_cap.glsl
  shaders/kernel.glsl)
