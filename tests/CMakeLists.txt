# One folder per module; every test executable is discovered by CTest.
include(GoogleTest)

# envlight_test(NAME SOURCES... LIBS ... [LABELS ...]): a GoogleTest executable with the
# bundled data path and the built tools' paths compiled in; its tests carry the label NAME
# and any LABELS (e.g. `accuracy`: `ctest -L accuracy`).
function(envlight_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main envlight::warnings)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}")
  target_compile_definitions(${name} PRIVATE
    ENVLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ENVLIGHT_CLI="$<TARGET_FILE:envlight>"
    ENVLIGHT_VIEW="$<TARGET_FILE:envlight-view>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${name};${ARG_LABELS}")
endfunction()

add_subdirectory(core)
add_subdirectory(sh)
add_subdirectory(occlusion)
add_subdirectory(gl)
add_subdirectory(color)
add_subdirectory(viewer)
add_subdirectory(cli)
add_subdirectory(stability)
add_subdirectory(bad_input)
add_subdirectory(bench)
add_subdirectory(accuracy)
add_subdirectory(consumer)
if(ENVLIGHT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
