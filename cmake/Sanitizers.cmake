# Sanitised builds, in their own build folders (scripts/test --sanitize: build-asan;
# scripts/fuzz: build-fuzz). Flags are added for every target of the project so the
# libraries under test are instrumented too; third-party libraries (Debian packages)
# are not, and are judged by their own maintainers.

# ASan + UBSan over the whole project and test suite (gcc or clang). UBSan findings are
# fatal (-fno-sanitize-recover) so a test that triggers one fails.
option(ENVLIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# libFuzzer targets in fuzz/ (clang only: gcc has no libFuzzer). Implies ASan + UBSan
# and coverage instrumentation of envlight's own code.
option(ENVLIGHT_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)

set(_envlight_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
if(ENVLIGHT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "envlight: ENVLIGHT_BUILD_FUZZERS needs clang (e.g. CC=clang-14 CXX=clang++-14); "
                        "the compiler is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(${_envlight_sanitizers} -fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory("${PROJECT_SOURCE_DIR}/fuzz" "${PROJECT_BINARY_DIR}/fuzz")
elseif(ENVLIGHT_SANITIZE)
  add_compile_options(${_envlight_sanitizers})
  add_link_options(-fsanitize=address,undefined)
endif()
