# `cmake --install build --prefix P`: the public headers, the static libraries, the
# executables and a CMake package, so that other projects can
#   find_package(envlight CONFIG REQUIRED COMPONENTS sh)   # or core, occlusion
# and link envlight::core, envlight::sh or envlight::occlusion (docs/python.md, "The CMake
# package"). Each component has its own targets file, found with only its own
# dependencies (envlightConfig.cmake.in), so a consumer of envlight::sh needs no GL,
# GLFW, ImGui, Embree or assimp.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ENVLIGHT_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/envlight" CACHE STRING
    "Where the CMake package (envlightConfig.cmake) is installed, relative to the prefix")

# Position-independent code, so the static libraries link into shared objects: the Python
# module (python/) and a consumer's plugins.
set_target_properties(envlight_core envlight_sh envlight_gl envlight_occlusion PROPERTIES
                      POSITION_INDEPENDENT_CODE ON)

# Components and their targets; envlight::gl (EGL contexts, RAII GL objects) is part of
# the occlusion component, whose GPU path and public headers use it.
set(_envlight_component_core envlight_core)
set(_envlight_component_sh envlight_sh)
set(_envlight_component_occlusion envlight_gl envlight_occlusion)
set_target_properties(envlight_core PROPERTIES EXPORT_NAME core)
set_target_properties(envlight_sh PROPERTIES EXPORT_NAME sh)
set_target_properties(envlight_gl PROPERTIES EXPORT_NAME gl)
set_target_properties(envlight_occlusion PROPERTIES EXPORT_NAME occlusion)

# A sanitised build's static libraries call the ASan/UBSan runtimes: consumers of the
# installed tree must link them too (the build tree gets them from add_link_options).
if(ENVLIGHT_SANITIZE OR ENVLIGHT_BUILD_FUZZERS)
  target_link_options(envlight_core INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()

foreach(component core sh occlusion)
  foreach(target IN LISTS _envlight_component_${component})
    string(REPLACE "envlight_" "" module "${target}")
    install(TARGETS ${target} EXPORT envlight-${component}-targets
            ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
            INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
    install(DIRECTORY "${PROJECT_SOURCE_DIR}/${module}/include/envlight"
            DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  endforeach()
  install(EXPORT envlight-${component}-targets NAMESPACE envlight::
          DESTINATION "${ENVLIGHT_INSTALL_CMAKEDIR}")
endforeach()

install(TARGETS envlight envlight-view RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# The OpenImageIO module core dlopen()s for non-EXR images (core/CMakeLists.txt): where
# core/src/oiio_module.cpp looks for it, beside the installed executables' lib/ folder.
install(TARGETS envlight_oiio LIBRARY DESTINATION "${ENVLIGHT_OIIO_MODULE_DIR}")

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/envlightConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/envlightConfig.cmake" INSTALL_DESTINATION "${ENVLIGHT_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/envlightConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/envlightConfig.cmake" "${PROJECT_BINARY_DIR}/envlightConfigVersion.cmake"
        DESTINATION "${ENVLIGHT_INSTALL_CMAKEDIR}")
