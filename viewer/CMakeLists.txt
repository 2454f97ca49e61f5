# envlight::viewer — rendering and display encoding, usable headless (no window code).
add_library(envlight_viewer STATIC
  src/auto_exposure.cpp
  src/camera.cpp
  src/compositor.cpp
  src/display.cpp
  src/scene_renderer.cpp)
add_library(envlight::viewer ALIAS envlight_viewer)
target_include_directories(envlight_viewer PUBLIC include)
envlight_embed_files(envlight_viewer NAMESPACE envlight::viewer::shaders FILES
  shaders/background.frag.glsl
  shaders/background.vert.glsl
  shaders/compare.frag.glsl
  shaders/display.frag.glsl
  shaders/marker.frag.glsl
  shaders/marker.vert.glsl
  shaders/mesh.frag.glsl
  shaders/mesh.vert.glsl)
target_link_libraries(envlight_viewer
  PUBLIC envlight::occlusion envlight::sh envlight::gl envlight::core glm::glm
  PRIVATE envlight::warnings)

# Dear ImGui's GLFW and OpenGL 3 backends. Debian's libimgui-dev ships the core as a
# static library and the backends only as example sources (possibly gzip-compressed, as
# Debian does with large files under /usr/share/doc): they are copied, decompressed when
# needed, into the build tree at configure time and compiled here, without envlight's
# warning flags (third-party code).
set(_imgui_backend_dir "/usr/share/doc/libimgui-dev/examples/backends")
set(_imgui_backend_sources)
foreach(_backend imgui_impl_glfw imgui_impl_opengl3)
  set(_out "${CMAKE_CURRENT_BINARY_DIR}/imgui_backends/${_backend}.cpp")
  if(EXISTS "${_imgui_backend_dir}/${_backend}.cpp")
    configure_file("${_imgui_backend_dir}/${_backend}.cpp" "${_out}" COPYONLY)
  elseif(EXISTS "${_imgui_backend_dir}/${_backend}.cpp.gz")
    find_program(ENVLIGHT_GZIP gzip REQUIRED)
    execute_process(COMMAND "${ENVLIGHT_GZIP}" -dc "${_imgui_backend_dir}/${_backend}.cpp.gz"
                    OUTPUT_FILE "${_out}" RESULT_VARIABLE _gz)
    if(NOT _gz EQUAL 0)
      message(FATAL_ERROR "envlight: cannot decompress ${_imgui_backend_dir}/${_backend}.cpp.gz")
    endif()
  else()
    message(FATAL_ERROR "envlight: Dear ImGui backend ${_backend}.cpp not found in ${_imgui_backend_dir}. "
                        "Install the Debian package 'libimgui-dev'.")
  endif()
  list(APPEND _imgui_backend_sources "${_out}")
endforeach()
add_library(envlight_imgui_backends STATIC ${_imgui_backend_sources})
# The OpenGL 3 backend takes its GL declarations from epoxy (the loader the rest of
# envlight uses) instead of its bundled gl3w: one loader per process.
target_compile_definitions(envlight_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(envlight_imgui_backends PRIVATE -include epoxy/gl.h -w)
target_include_directories(envlight_imgui_backends SYSTEM PUBLIC /usr/include/imgui /usr/include/imgui/backends)
target_link_libraries(envlight_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::EPOXY glfw)

# The viewer's state, script, settings, camera and environment model: no window, no GL,
# so tests/viewer links it directly.
add_library(envlight_view_core STATIC
  app/auto_quality_setting.cpp
  app/environment_model.cpp
  app/environment_worker.cpp
  app/orbit_camera.cpp
  app/polygon_lights.cpp
  app/relighter.cpp
  app/scene_source.cpp
  app/screenshot.cpp
  app/script.cpp
  app/settings.cpp
  app/view_state.cpp
  app/visibility_worker.cpp)
target_include_directories(envlight_view_core PUBLIC app)
target_link_libraries(envlight_view_core
  PUBLIC envlight::viewer
  PRIVATE nlohmann_json::nlohmann_json TBB::tbb Threads::Threads envlight::warnings)

# envlight-view — the interactive window (GLFW + Dear ImGui).
add_executable(envlight-view
  app/app.cpp
  app/app_input.cpp
  app/app_sync.cpp
  app/display_output.cpp
  app/glfw_context.cpp
  app/imgui_layer.cpp
  app/main.cpp
  app/overlays.cpp
  app/relight_engine.cpp
  app/ui_panels.cpp)
target_link_libraries(envlight-view PRIVATE envlight_view_core envlight::viewer envlight_imgui_backends glfw
                                            CLI11::CLI11 Threads::Threads envlight::warnings)
# The OCIO display transform (envlight::color) when that module is part of the build; the
# sRGB encoding of envlight::viewer otherwise. A generator expression, so the order in
# which the top-level CMakeLists adds the two folders does not matter.
target_link_libraries(envlight-view PRIVATE $<$<TARGET_EXISTS:envlight_color>:envlight_color>)
target_compile_definitions(envlight-view PRIVATE
  ENVLIGHT_VIEW_HAS_COLOR=$<TARGET_EXISTS:envlight_color>)
