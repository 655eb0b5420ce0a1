# examples/colliders_test: the twelve models' colliders, a player walking into them, the debugger's
# wireframes and panel, and every contact verdict checked live by the exact oracle (CGAL).
if(TARGET fw_sample AND TARGET fw_ui AND TARGET oracle_live)
  add_executable(colliders_test main.cpp)
  target_link_libraries(colliders_test PRIVATE fw_sample fw_ui fw_debug oracle_live fw_world fw_render fw_scene fw_core
                        testbed_warnings)
  target_compile_definitions(colliders_test PRIVATE SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(colliders_test testbed_shaders)
endif()
