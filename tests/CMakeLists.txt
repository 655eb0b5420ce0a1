# Each tests/<area>/ folder has its own CMakeLists.txt with its GoogleTest executables.
include(GoogleTest)
file(GLOB areas LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area IN LISTS areas)
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
