envlight_test(viewer_tests SOURCES render_test.cpp LIBS envlight::viewer)
envlight_test(viewer_app_tests SOURCES app_test.cpp relight_test.cpp polygon_light_test.cpp LIBS envlight_view_core)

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
# Sanitised, the windowed viewer runs without LeakSanitizer (AddressSanitizer and UBSan
# stay on): at its exit, with the OpenImageIO module loaded for the PNG screenshot,
# LeakSanitizer's own tracer crashed (signal 11, "LeakSanitizer has encountered a fatal
# error") in most runs, and in every run with the module preloaded. That is the
# sanitiser failing, not a finding; the viewer's code runs under LeakSanitizer in
# viewer_app_tests.
# (Appended to the pass's own ASAN_OPTIONS, scripts/test, as ":detect_leaks=0": the last
# value of an option wins.)
if(ENVLIGHT_SANITIZE)
  set_property(TEST viewer.window_screenshot viewer.window_script APPEND PROPERTY
    ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()
