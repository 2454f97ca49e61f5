# libFuzzer targets (ENVLIGHT_BUILD_FUZZERS, clang only; cmake/Sanitizers.cmake adds this
# folder and instruments the whole project). scripts/fuzz builds them in build-fuzz and
# runs each from its seed corpus in corpus/<target>/.
function(envlight_fuzzer name source)
  add_executable(${name} ${source} fuzz_temp_file.h)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

envlight_fuzzer(fuzz_lights_json lights_json_fuzzer.cpp envlight::sh)
envlight_fuzzer(fuzz_sh_json sh_json_fuzzer.cpp envlight::sh)
envlight_fuzzer(fuzz_mesh mesh_fuzzer.cpp envlight::occlusion)
envlight_fuzzer(fuzz_environment environment_fuzzer.cpp envlight::sh envlight::core)
