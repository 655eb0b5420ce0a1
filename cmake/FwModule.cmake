# Helpers shared by the project's CMakeLists files.

# fw_add_module(NAME [STATIC] SOURCES src... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...] [INCLUDE_DIRS ...])
# One framework module: the library fw_NAME built from SOURCES, its alias fw::NAME, its public
# include/ folder (plus any extra INCLUDE_DIRS), and testbed_warnings for its own sources.
function(fw_add_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "STATIC" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS;INCLUDE_DIRS")
  set(type)
  if(arg_STATIC)
    set(type STATIC)
  endif()
  add_library(fw_${name} ${type} ${arg_SOURCES})
  add_library(fw::${name} ALIAS fw_${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_include_directories(fw_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${arg_INCLUDE_DIRS})
  endif()
  target_link_libraries(fw_${name} PUBLIC ${arg_PUBLIC_DEPS} PRIVATE ${arg_PRIVATE_DEPS} testbed_warnings)
endfunction()

# fw_add_subfolders(): add_subdirectory for every folder below the current one that has a
# CMakeLists.txt (examples/, tests/ ...), so a new folder needs no edit here.
function(fw_add_subfolders)
  file(GLOB dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(dir IN LISTS dirs)
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
