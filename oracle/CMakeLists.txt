# Independent references: cgal/ (exact intersection), embree/ (BVH ground truth),
# cpu_shading/ (reference renderer). Each folder is its own target (oracle::<name>).
foreach(o cgal embree cpu_shading)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${o}/CMakeLists.txt)
    add_subdirectory(${o})
  endif()
endforeach()
