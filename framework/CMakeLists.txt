# The library: one folder and one CMake target per module (fw::<module>).
# Dependencies point down (docs/architecture.md): render -> scene, world -> scene and collision,
# debug -> gpu, world and collision, ui -> debug, gpu -> collision, core -> base, sample -> render and core.
foreach(module base collision cases differential plugin core scene world gpu debug render ui sample)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
