# cmake -DMODE=sh|all|missing -DPREFIX=... -DSOURCE=... -DBINARY=... -DGENERATOR=... -DCXX=...
#       [-DLAUNCHER=ccache] -P run_consumer.cmake
# Configures the consumer project against the installed prefix only (no package registry,
# nothing from the build tree), builds it and runs what it built.
file(REMOVE_RECURSE "${BINARY}")
set(args -S "${SOURCE}" -B "${BINARY}" -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release -DCONSUMER_MODE=${MODE}
         -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_PREFIX_PATH=${PREFIX}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(LAUNCHER)
  list(APPEND args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
if(MODE STREQUAL "sh")
  # A consumer of envlight::sh must not even look for these.
  list(APPEND args -DCMAKE_DISABLE_FIND_PACKAGE_glfw3=ON -DCMAKE_DISABLE_FIND_PACKAGE_embree=ON
                   -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON)
elseif(MODE STREQUAL "missing")
  list(APPEND args -DCMAKE_DISABLE_FIND_PACKAGE_embree=ON)
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" ${args} COMMAND_ERROR_IS_FATAL ANY)
if(MODE STREQUAL "missing")
  return()  # the checks are the configuration's
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY}" COMMAND_ERROR_IS_FATAL ANY)
set(programs sh_consumer)
if(MODE STREQUAL "all")
  list(APPEND programs occlusion_consumer)
endif()
foreach(p IN LISTS programs)
  execute_process(COMMAND "${BINARY}/${p}" COMMAND_ERROR_IS_FATAL ANY)
endforeach()
if(MODE STREQUAL "sh")
  # The installed OpenImageIO module, named explicitly: a consumer's executable is not
  # beside the prefix, and the build tree's copy must not be what answers.
  file(GLOB_RECURSE module "${PREFIX}/*/envlight/envlight_oiio.so")
  if(NOT module)
    message(FATAL_ERROR "consumer: no envlight/envlight_oiio.so under ${PREFIX}")
  endif()
  set(ENV{ENVLIGHT_OIIO_MODULE} "${module}")
  execute_process(COMMAND "${BINARY}/image_consumer" "${BINARY}" OUTPUT_VARIABLE out
                  COMMAND_ERROR_IS_FATAL ANY)
  message(STATUS "${out}")
  string(FIND "${out}" "from ${module}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "consumer: image_consumer did not use ${module}:\n${out}")
  endif()
endif()
