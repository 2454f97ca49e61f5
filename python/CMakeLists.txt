# The Python module `envlight` (docs/python.md): a package folder with __init__.py and the
# pybind11 extension _envlight, laid out the same in the build tree (build/python: put
# it on PYTHONPATH) and under the prefix (Debian's python3 layout, dist-packages).
set(ENVLIGHT_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where the Python package envlight is installed, relative to the prefix (Debian's python3 layout)")
set(ENVLIGHT_PYTHON_BUILD_DIR "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)

# NO_EXTRAS: no link-time optimisation, which would relink all of envlight's static
# libraries per build for nothing measurable in a binding layer.
pybind11_add_module(envlight_python MODULE NO_EXTRAS
  src/module.cpp
  src/arrays.cpp
  src/errors.cpp
  src/sh_bindings.cpp
  src/model_bindings.cpp
  src/bake_bindings.cpp
  src/occlusion_bindings.cpp
  # The CLI's input policy for environment maps (cubemaps, negatives, NaN) and its bake
  # decision, the same for envlight.bake(path) and envlight.load_environment as for
  # `envlight bake`.
  "${PROJECT_SOURCE_DIR}/cli/environment_input.cpp"
  "${PROJECT_SOURCE_DIR}/cli/bake_choice.cpp")
set_target_properties(envlight_python PROPERTIES
  OUTPUT_NAME _envlight
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/envlight")
target_include_directories(envlight_python PRIVATE "${PROJECT_SOURCE_DIR}/cli" src)
target_link_libraries(envlight_python PRIVATE
  envlight::occlusion envlight::sh envlight::core nlohmann_json::nlohmann_json envlight::warnings)

set(_envlight_python_files __init__.py _errors.py sh.py)
foreach(f IN LISTS _envlight_python_files)
  configure_file("envlight/${f}" "${CMAKE_CURRENT_BINARY_DIR}/envlight/${f}" COPYONLY)
  install(FILES "envlight/${f}" DESTINATION "${ENVLIGHT_PYTHON_INSTALL_DIR}/envlight")
endforeach()
install(TARGETS envlight_python LIBRARY DESTINATION "${ENVLIGHT_PYTHON_INSTALL_DIR}/envlight")
