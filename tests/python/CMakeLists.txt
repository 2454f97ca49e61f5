# The Python module against the C++ library and the CLI (pytest from Debian's
# python3-pytest, the interpreter the module is built for). One ctest test per file.
add_executable(sh_projection_dump sh_projection_dump.cpp)
target_link_libraries(sh_projection_dump PRIVATE envlight::sh envlight::warnings)

set(_env
  "PYTHONPATH=${ENVLIGHT_PYTHON_BUILD_DIR}"
  "ENVLIGHT_CLI=$<TARGET_FILE:envlight>"
  "ENVLIGHT_PROJECTION_DUMP=$<TARGET_FILE:sh_projection_dump>"
  "ENVLIGHT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1")
foreach(name sh model bake occlusion errors)
  add_test(NAME python_${name}
           COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
                   "--basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp_${name}"  # its own, inside the build
                   "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py")
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${_env}" LABELS python)
endforeach()

# The installed module (consumer_install's prefix, Debian's python3 layout) imports and works
# from there alone, without the build tree on the path.
add_test(NAME python_installed
         COMMAND "${Python3_EXECUTABLE}" -c
                 "import envlight, numpy; assert envlight.__file__.startswith('${ENVLIGHT_TEST_PREFIX}/'), envlight.__file__; c = envlight.sh.project(numpy.ones((4, 8, 3), numpy.float32), 1); assert abs(c[0, 0] - 3.5449077018110318) < 1e-12, c")
set_tests_properties(python_installed PROPERTIES
  ENVIRONMENT "PYTHONPATH=${ENVLIGHT_TEST_PREFIX}/${ENVLIGHT_PYTHON_INSTALL_DIR};PYTHONDONTWRITEBYTECODE=1"
  FIXTURES_REQUIRED envlight_installed LABELS python)
