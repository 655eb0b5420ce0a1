# examples/deferred_shading: the sample (main.cpp) and the two parts its tests use too: the moving
# lights (a pure function of the frame index) and the difference-from-forward heat map pass.
if(TARGET fw_sample)
  add_library(deferred_shading_parts STATIC moving_lights.cpp difference_heat_map.cpp)
  target_include_directories(deferred_shading_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(deferred_shading_parts PUBLIC fw_render fw_gpu fw_scene fw_core PRIVATE testbed_warnings)
  add_executable(deferred_shading main.cpp)
  target_link_libraries(deferred_shading PRIVATE deferred_shading_parts fw_sample fw_ui fw_world testbed_warnings)
  target_compile_definitions(deferred_shading PRIVATE SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(deferred_shading testbed_shaders)
endif()
