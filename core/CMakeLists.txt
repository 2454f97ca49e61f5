# envlight::core — the error type, images and their I/O, the lat-long convention.
include(GNUInstallDirs)
configure_file(src/version.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/version.cpp" @ONLY)
add_library(envlight_core STATIC
  src/atomic_file.cpp
  src/cubemap.cpp
  src/cubemap_io.cpp
  src/data_paths.cpp
  src/exr_file.cpp
  src/file_extension.cpp
  src/huge_pages.cpp
  src/image.cpp
  src/image_file.cpp
  src/image_io.cpp
  src/latlong.cpp
  src/oiio_file.cpp
  src/oiio_module.cpp
  src/png_check.cpp
  src/text_file.cpp
  "${CMAKE_CURRENT_BINARY_DIR}/version.cpp")
add_library(envlight::core ALIAS envlight_core)
# Installed headers: cmake/Install.cmake.
target_include_directories(envlight_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/oiio")
# OpenEXR directly; OpenImageIO only through the module below, dlopen()ed on first need
# (docs/design.md, "Image I/O and start-up"), so nothing linking core loads OIIO at start.
target_link_libraries(envlight_core
  PUBLIC glm::glm
  PRIVATE OpenEXR::OpenEXR ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:envlight::warnings>)
target_compile_definitions(envlight_core PRIVATE ENVLIGHT_DATA_DIR="${ENVLIGHT_DATA_DIR}")

# The OpenImageIO module: every non-EXR format, behind the C interface of
# oiio/envlight_oiio_abi.h. Installed to <libdir>/envlight (cmake/Install.cmake); core
# looks for it where oiio_module.cpp says, using the places defined here.
add_library(envlight_oiio MODULE oiio/envlight_oiio.cpp)
set_target_properties(envlight_oiio PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(envlight_oiio PRIVATE PkgConfig::OIIO envlight::warnings)
set(ENVLIGHT_OIIO_MODULE_DIR "${CMAKE_INSTALL_LIBDIR}/envlight" CACHE INTERNAL
    "Where the OpenImageIO module is installed, relative to the prefix")
file(RELATIVE_PATH _envlight_oiio_from_bindir "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${ENVLIGHT_OIIO_MODULE_DIR}")
target_compile_definitions(envlight_core PRIVATE
  ENVLIGHT_OIIO_MODULE_NAME="$<TARGET_FILE_NAME:envlight_oiio>"
  ENVLIGHT_OIIO_MODULE_FROM_BINDIR="${_envlight_oiio_from_bindir}"
  ENVLIGHT_OIIO_MODULE_INSTALLED="${CMAKE_INSTALL_PREFIX}/${ENVLIGHT_OIIO_MODULE_DIR}/$<TARGET_FILE_NAME:envlight_oiio>"
  ENVLIGHT_OIIO_MODULE_BUILT="$<TARGET_FILE:envlight_oiio>"
  ENVLIGHT_BUILD_DIR="${PROJECT_BINARY_DIR}")
# Whatever links core may read a non-EXR file: build the module with it.
add_dependencies(envlight_core envlight_oiio)
