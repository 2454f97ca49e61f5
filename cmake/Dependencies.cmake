# Finds every third-party dependency from Debian 12 packages. A missing one stops
# configuration with the name of the package that provides it (scripts/install-deps
# installs them all).

function(envlight_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "envlight: ${what} not found. Install the Debian package '${package}' "
                        "(or run scripts/install-deps).")
  endif()
endfunction()

find_package(PkgConfig QUIET)
envlight_require(PKG_CONFIG_FOUND "pkg-config" "pkg-config")

find_package(Threads REQUIRED)

# Debian's OpenImageIO CMake config names /usr/include/opencv4 even without OpenCV
# installed; its pkg-config file has no such problem.
pkg_check_modules(OIIO QUIET IMPORTED_TARGET OpenImageIO)
envlight_require(OIIO_FOUND "OpenImageIO" "libopenimageio-dev")

find_package(OpenEXR CONFIG QUIET)
envlight_require(OpenEXR_FOUND "OpenEXR" "libopenexr-dev")

# Debian's OCIO CMake config sits outside CMake's search path; its pkg-config file works.
pkg_check_modules(OCIO QUIET IMPORTED_TARGET OpenColorIO)
envlight_require(OCIO_FOUND "OpenColorIO" "libopencolorio-dev")

find_package(glfw3 CONFIG QUIET)
envlight_require(glfw3_FOUND "GLFW 3" "libglfw3-dev")

find_package(glm CONFIG QUIET)
envlight_require(glm_FOUND "GLM" "libglm-dev")

pkg_check_modules(EPOXY QUIET IMPORTED_TARGET epoxy)
envlight_require(EPOXY_FOUND "libepoxy" "libepoxy-dev")

pkg_check_modules(EGL QUIET IMPORTED_TARGET egl)
envlight_require(EGL_FOUND "EGL" "libegl-dev")

find_package(embree 3 CONFIG QUIET)
envlight_require(embree_FOUND "Embree 3" "libembree-dev")

find_package(assimp CONFIG QUIET)
envlight_require(assimp_FOUND "assimp" "libassimp-dev")

# Dear ImGui: Debian ships the core as a static library and the backends as sources.
pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
envlight_require(IMGUI_FOUND "Dear ImGui" "libimgui-dev")
set(ENVLIGHT_IMGUI_BACKENDS "/usr/share/doc/libimgui-dev/examples/backends")
if(NOT EXISTS "${ENVLIGHT_IMGUI_BACKENDS}/imgui_impl_glfw.cpp")
  message(FATAL_ERROR "envlight: Dear ImGui backend sources not found in ${ENVLIGHT_IMGUI_BACKENDS}. "
                      "Install the Debian package 'libimgui-dev'.")
endif()

find_package(nlohmann_json 3 CONFIG QUIET)
envlight_require(nlohmann_json_FOUND "nlohmann-json" "nlohmann-json3-dev")

find_package(CLI11 CONFIG QUIET)
envlight_require(CLI11_FOUND "CLI11" "libcli11-dev")

find_package(TBB CONFIG QUIET)
envlight_require(TBB_FOUND "oneTBB" "libtbb-dev")

if(ENVLIGHT_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  envlight_require(GTest_FOUND "GoogleTest" "libgtest-dev")
endif()
if(ENVLIGHT_BUILD_BENCH)
  find_package(benchmark CONFIG QUIET)
  envlight_require(benchmark_FOUND "Google Benchmark" "libbenchmark-dev")
endif()

# Debian's python3 (/usr/bin/python3) first: its numpy, pytest and dist-packages are what
# the Python module is built, tested and installed for; a python3 earlier on PATH (pyenv,
# conda) has none of them. -DPython3_EXECUTABLE=... chooses another.
if(EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 interpreter")
endif()
# The Python module is not built in sanitised builds (ENVLIGHT_SANITIZE,
# ENVLIGHT_BUILD_FUZZERS: cmake/Sanitizers.cmake): an ASan-instrumented extension only
# loads into an interpreter started with the sanitizer runtimes preloaded (LD_PRELOAD of
# libasan and libubsan), which then also judge CPython's and numpy's own code. The normal
# build tests the module; the sanitised one tests the libraries it wraps.
if((ENVLIGHT_SANITIZE OR ENVLIGHT_BUILD_FUZZERS) AND ENVLIGHT_BUILD_PYTHON)
  message(STATUS "envlight: sanitised build: the Python module is not built (cmake/Dependencies.cmake)")
  set(ENVLIGHT_BUILD_PYTHON OFF)
endif()
if(ENVLIGHT_BUILD_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  envlight_require(Python3_Development.Module_FOUND "Python 3 headers (for the Python module)" "python3-dev")
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE _envlight_no_numpy
                  OUTPUT_QUIET ERROR_QUIET)
  if(_envlight_no_numpy)
    message(FATAL_ERROR "envlight: ${Python3_EXECUTABLE} cannot import numpy. Install the Debian package "
                        "'python3-numpy' (or configure with -DENVLIGHT_BUILD_PYTHON=OFF).")
  endif()
  find_package(pybind11 CONFIG QUIET)
  envlight_require(pybind11_FOUND "pybind11" "pybind11-dev")
else()
  find_package(Python3 COMPONENTS Interpreter QUIET)
endif()
