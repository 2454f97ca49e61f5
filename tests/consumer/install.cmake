# cmake -DBUILD=<build folder> -DPREFIX=<prefix> -P install.cmake: a fresh install.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}"
                OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
foreach(f include/envlight/sh/project.h include/envlight/core/error.h include/envlight/occlusion/mesh.h
          lib/cmake/envlight/envlightConfig.cmake lib/cmake/envlight/envlight-sh-targets.cmake)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "install: ${PREFIX}/${f} is missing")
  endif()
endforeach()
