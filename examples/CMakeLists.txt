# Examples: every subfolder with a CMakeLists.txt (plugins/: collider plug-ins for `testbed collide
# --impl plugin:PATH.so`, built against include/testbed/collider_plugin.h alone).
file(GLOB example_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS example_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
