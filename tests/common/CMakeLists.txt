# tests/common: helpers shared by the test areas. test_image_check compares a rendered image with a
# reference (oracle/cpu_shading's metrics and tolerance, docs/rendering.md) and, when it fails, leaves the
# result, reference and difference heat-map PNGs for a person to look at (README "a test fails with
# images"). Link it: target_link_libraries(<tests> PRIVATE test_image_check).
if(TARGET oracle_cpu_shading)
  add_library(test_image_check STATIC image_check.cpp)
  target_include_directories(test_image_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_image_check PUBLIC oracle_cpu_shading GTest::gtest PRIVATE fw_scene testbed_warnings)
endif()

# test_vulkan: the validated Context and the GoogleTest fixture every GPU test uses
# (vulkan_fixture.hpp). Link it: target_link_libraries(<tests> PRIVATE test_vulkan).
add_library(test_vulkan INTERFACE)
target_include_directories(test_vulkan INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_vulkan INTERFACE fw_core GTest::gtest)
