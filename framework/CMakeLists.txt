# The library: one folder and one CMake target per module (fw::<module>).
# Dependencies point down (docs/architecture.md): render -> scene, world -> scene and collision,
# debug -> gpu and collision, gpu -> collision, core -> base, sample -> render and core.
foreach(module base collision cases differential plugin core scene world gpu debug render sample)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
