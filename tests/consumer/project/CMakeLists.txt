# A project that uses envlight as others would: from an installed tree, through
# find_package (cmake/envlightConfig.cmake.in). tests/consumer/CMakeLists.txt configures,
# builds and runs it against `cmake --install` of the build, in three modes:
#   sh       COMPONENTS sh, with GLFW, Embree and assimp made unfindable: it must need none
#            of them, nor define any GL target; also links envlight::core alone for image
#            I/O (EXR through OpenEXR, PNG through the installed OpenImageIO module)
#   all      a plain find_package: all three components; links envlight::sh and
#            envlight::occlusion
#   missing  a plain find_package with Embree unfindable: core and sh load, occlusion is
#            reported missing; asking for COMPONENTS occlusion then fails
cmake_minimum_required(VERSION 3.25)
project(envlight_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CONSUMER_MODE "all" CACHE STRING "sh, all or missing")

if(CONSUMER_MODE STREQUAL "sh")
  find_package(envlight 0.1 CONFIG REQUIRED COMPONENTS sh)
  foreach(t envlight::occlusion envlight::gl PkgConfig::EPOXY PkgConfig::EGL embree glfw assimp::assimp)
    if(TARGET ${t})
      message(FATAL_ERROR "consumer: COMPONENTS sh defined ${t}")
    endif()
  endforeach()
  add_executable(sh_consumer sh_consumer.cpp)
  target_link_libraries(sh_consumer PRIVATE envlight::sh)
  add_executable(image_consumer image_consumer.cpp)
  target_link_libraries(image_consumer PRIVATE envlight::core)
elseif(CONSUMER_MODE STREQUAL "all")
  find_package(envlight 0.1 CONFIG REQUIRED)
  if(NOT envlight_occlusion_FOUND OR NOT TARGET envlight::occlusion)
    message(FATAL_ERROR "consumer: a plain find_package(envlight) did not give envlight::occlusion")
  endif()
  add_executable(sh_consumer sh_consumer.cpp)
  target_link_libraries(sh_consumer PRIVATE envlight::sh)
  add_executable(occlusion_consumer occlusion_consumer.cpp)
  target_link_libraries(occlusion_consumer PRIVATE envlight::occlusion)
elseif(CONSUMER_MODE STREQUAL "missing")
  find_package(envlight 0.1 CONFIG REQUIRED)
  if(NOT TARGET envlight::sh OR envlight_occlusion_FOUND OR TARGET envlight::occlusion)
    message(FATAL_ERROR "consumer: without Embree, find_package(envlight) must give sh and not occlusion")
  endif()
  find_package(envlight 0.1 CONFIG COMPONENTS occlusion)
  if(envlight_FOUND)
    message(FATAL_ERROR "consumer: COMPONENTS occlusion was found without Embree")
  endif()
  message(STATUS "consumer: envlight::occlusion refused without Embree: ${envlight_NOT_FOUND_MESSAGE}")
else()
  message(FATAL_ERROR "consumer: unknown CONSUMER_MODE '${CONSUMER_MODE}'")
endif()
