# fw::plugin: bring your own collider (issue 11). Loads a user's shared library written against
# include/testbed/collider_plugin.h (the C ABI), converts fw::collision::Collider trees to its C
# structs, runs it isolated in a forked worker process with a per-case watchdog, puts it beside the
# built-in implementations behind one interface, and shrinks failing cases to minimal regression
# cases. No oracle here: the testbed and the tests pass the judge in (the library never depends on
# oracle/).
add_library(fw_plugin src/c_shapes.cpp src/library.cpp src/worker.cpp src/implementation.cpp src/shrink.cpp)
add_library(fw::plugin ALIAS fw_plugin)
target_include_directories(fw_plugin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(fw_plugin PUBLIC fw_collision fw_cases PRIVATE testbed_warnings ${CMAKE_DL_LIBS})
