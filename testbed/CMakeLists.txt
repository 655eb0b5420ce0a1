# The `testbed` program: main.cpp parses the command line with CLI11 and dispatches to one file per
# subcommand (*.cpp here), each added by the function command.hpp declares for it. It links every
# framework module and oracle that exists.
file(GLOB testbed_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(testbed ${testbed_sources})
target_include_directories(testbed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(testbed PRIVATE testbed_warnings CLI11::CLI11 nlohmann_json::nlohmann_json testbed_stb)
foreach(lib bench_lights fw_debug_lines fw_core fw_gpu fw_render fw_world fw_debug fw_ui fw_sample fw_collision fw_cases fw_plugin fw_scene oracle_cgal oracle_live oracle_embree oracle_cpu_shading)
  if(TARGET ${lib})
    target_link_libraries(testbed PRIVATE ${lib})
  endif()
endforeach()
add_dependencies(testbed testbed_shaders)
# Where the program finds compiled shaders and the source tree's scenes by default.
target_compile_definitions(testbed PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The build type `testbed report` shows in its environment table.
target_compile_definitions(testbed PRIVATE TESTBED_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
