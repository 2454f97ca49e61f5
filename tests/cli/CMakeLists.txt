envlight_test(cli_tests SOURCES bake_ringing_test.cpp cli_test.cpp image_module_test.cpp occlusion_gpu_test.cpp
  render_command_test.cpp polygon_light_cli_test.cpp LIBS envlight::color envlight::sh envlight::core nlohmann_json::nlohmann_json)
add_dependencies(cli_tests envlight)
