# cmake -DBUILD=<build folder> -DPREFIX=<prefix> -P install.cmake: a fresh install.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}"
                OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
foreach(f include/envlight/sh/project.h include/envlight/core/error.h include/envlight/occlusion/mesh.h
          lib/cmake/envlight/envlightConfig.cmake lib/cmake/envlight/envlight-sh-targets.cmake
          lib/envlight/envlight_oiio.so)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "install: ${PREFIX}/${f} is missing")
  endif()
endforeach()
# The installed executables find the installed OpenImageIO module beside them (bin/ ->
# lib/envlight/, core/src/oiio_module.cpp), not the build tree's: `envlight info` says which
# it loaded before it makes an OpenGL context (whose outcome does not matter here).
execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=ENVLIGHT_OIIO_MODULE "${PREFIX}/bin/envlight" info
                OUTPUT_VARIABLE out ERROR_QUIET)
string(FIND "${out}" "(${PREFIX}/lib/envlight/envlight_oiio.so)" at)
if(at EQUAL -1)
  message(FATAL_ERROR "install: ${PREFIX}/bin/envlight info did not load ${PREFIX}/lib/envlight/envlight_oiio.so:\n${out}")
endif()
