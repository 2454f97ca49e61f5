# Bad inputs through the built CLI: committed files in corpus/, plus cases generated at
# test time (generated_inputs.cpp). Each asserts the exit code, the message and that no
# output or temporary file is left.
envlight_test(bad_input_tests
  SOURCES bad_input_test.cpp interrupt_test.cpp gl_fault_test.cpp generated_inputs.cpp
  LIBS envlight::core)
target_compile_definitions(bad_input_tests PRIVATE ENVLIGHT_BAD_INPUT_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
add_dependencies(bad_input_tests envlight)
