# The library: one folder and one CMake target per module (fw::<module>).
# Dependencies point down (docs/architecture.md): render -> scene, gpu -> collision, core -> base.
foreach(module base collision cases differential plugin core scene gpu debug render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
