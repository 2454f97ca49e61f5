envlight_test(viewer_tests SOURCES render_test.cpp LIBS envlight::viewer)
envlight_test(viewer_app_tests SOURCES app_test.cpp relight_test.cpp polygon_light_test.cpp
              environment_worker_test.cpp LIBS envlight_view_core)

# The window path: a real GLFW window under Xvfb (llvmpipe). Both tests start Xvfb, so
# they hold the "xvfb" lock: xvfb-run -a picks a free display, but racing servers can
# still collide on one.
find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
  message(FATAL_ERROR "envlight: xvfb-run not found (Debian package 'xvfb'); the window tests need it")
endif()
add_test(NAME viewer.window_screenshot
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/window_screenshot_test.sh" "${XVFB_RUN}" "$<TARGET_FILE:envlight-view>"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(viewer.window_screenshot PROPERTIES RESOURCE_LOCK xvfb LABELS viewer_window)

# Scripted window tests (GoogleTest). One process runs them all: its fixture starts the
# viewer once for most checks, which a per-test discovery would repeat.
add_executable(viewer_window_tests window_test.cpp)
target_link_libraries(viewer_window_tests PRIVATE envlight::core glm::glm GTest::gtest GTest::gtest_main
                                                  envlight::warnings)
target_compile_definitions(viewer_window_tests PRIVATE
  ENVLIGHT_VIEW="$<TARGET_FILE:envlight-view>"
  ENVLIGHT_XVFB_RUN="${XVFB_RUN}"
  ENVLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(viewer_window_tests PRIVATE "${PROJECT_SOURCE_DIR}")
add_dependencies(viewer_window_tests envlight-view)
add_test(NAME viewer.window_script COMMAND viewer_window_tests)
set_tests_properties(viewer.window_script PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 240 LABELS viewer_window)
