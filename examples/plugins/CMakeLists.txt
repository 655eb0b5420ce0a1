# Example collider plug-ins. Each is built exactly as a user would build theirs: one source file,
# the one public header folder (include/, for testbed/collider_plugin.h) and nothing else - no
# project target is linked and no other include directory is visible, so a stray project #include
# fails to compile. They land in <build>/examples/plugins/lib<name>.so.
#   corner_sat    the course's corner-projection SAT (the legacy algorithm as a student writes it), C89
#   ericson_sat   a textbook float SAT in the style of Ericson's Real-Time Collision Detection, C++
#   gjk_epa       contacts (ABI 2, testbed_contact): textbook GJK + EPA in double, C99
function(testbed_collider_plugin name source)
  add_library(${name} MODULE ${source})
  set_target_properties(${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/include)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()

testbed_collider_plugin(corner_sat corner_sat.c)
set_target_properties(corner_sat PROPERTIES C_STANDARD 90 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(corner_sat PRIVATE m)

testbed_collider_plugin(ericson_sat ericson_sat.cpp)

testbed_collider_plugin(gjk_epa gjk_epa.c)
set_target_properties(gjk_epa PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(gjk_epa PRIVATE m)
