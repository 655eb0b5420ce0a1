# examples/scene_integration: a scene built entirely from JSON, reloaded while the sample runs.
if(TARGET fw_sample)
  add_executable(scene_integration main.cpp)
  target_link_libraries(scene_integration PRIVATE fw_sample fw_ui fw_world fw_render fw_scene fw_core testbed_warnings)
  target_compile_definitions(scene_integration PRIVATE SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(scene_integration testbed_shaders)
endif()
