# The CMake package, as a consumer uses it: install this build to a prefix inside the
# build folder (consumer_install, the fixture), then configure, build and run the project
# in project/ against it in each of its modes (project/CMakeLists.txt says what each
# checks). In a sanitised build the installed envlight::core carries the sanitizer link
# flags (cmake/Install.cmake), so the consumer links their runtimes too.
set(_prefix "${CMAKE_CURRENT_BINARY_DIR}/prefix")
set(ENVLIGHT_TEST_PREFIX "${_prefix}" PARENT_SCOPE)  # tests/python: the installed module
add_test(NAME consumer_install
         COMMAND "${CMAKE_COMMAND}" -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${_prefix}
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/install.cmake")
set_tests_properties(consumer_install PROPERTIES FIXTURES_SETUP envlight_installed LABELS consumer)
foreach(mode sh all missing)
  add_test(NAME consumer_${mode}
           COMMAND "${CMAKE_COMMAND}" -DMODE=${mode} -DPREFIX=${_prefix}
                   -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/project -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/${mode}
                   -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
                   -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake")
  set_tests_properties(consumer_${mode} PROPERTIES FIXTURES_REQUIRED envlight_installed LABELS consumer)
endforeach()
