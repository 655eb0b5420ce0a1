# examples/complete_example: a capsule player walking among obstacles with fitted OBBs (move and
# slide), a follow camera, many moving lights in the scene's deferred mode, the debugger and panel.
if(TARGET fw_sample AND TARGET fw_ui)
  add_executable(complete_example main.cpp)
  target_link_libraries(complete_example PRIVATE fw_sample fw_ui fw_debug fw_world fw_render fw_scene fw_core
                        testbed_warnings)
  target_compile_definitions(complete_example PRIVATE SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(complete_example testbed_shaders)
endif()
