# fw::plugin: bring your own collider (README.md). Loads a user's shared library written against
# include/testbed/collider_plugin.h (the C ABI), converts fw::collision::Collider trees to its C
# structs, runs it isolated in a forked worker process with a per-case watchdog, puts it beside the
# built-in implementations behind one interface, and shrinks failing cases to minimal regression
# cases. No oracle here: the testbed and the tests pass the judge in (the library never depends on
# oracle/).
fw_add_module(plugin
  SOURCES src/c_shapes.cpp src/library.cpp src/worker.cpp src/implementation.cpp src/shrink.cpp
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/include
  PUBLIC_DEPS fw_collision fw_cases
  PRIVATE_DEPS ${CMAKE_DL_LIBS})
