# fw::plugin: bring your own collider. Loads a user's shared library written against
# include/testbed/collider_plugin.h (the C ABI), converts fw::collision::Collider trees to its C
# structs, runs it isolated in a forked worker process with a per-case watchdog, and puts it behind
# fw::differential's Implementation beside the built-in ones (makeImplementation parses --impl).
fw_add_module(plugin
  SOURCES src/abi_v1.cpp src/c_shapes.cpp src/library.cpp src/worker.cpp src/plugin_implementation.cpp
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/include
  PUBLIC_DEPS fw_collision fw_differential
  PRIVATE_DEPS ${CMAKE_DL_LIBS})
