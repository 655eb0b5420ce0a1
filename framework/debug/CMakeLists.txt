# fw::debug_lines: the wireframe collider debugger's CPU half (ColliderShow): the line buffer
# (position, RGBA8, collider tag) filled by one free function per world shape, tree boxes by depth,
# contacts (witness points, normal arrows), and the per-collider state that rewrites only what changed. No Vulkan: it builds and tests on any
# machine (docs/debugger.md).
fw_add_module(debug_lines
  SOURCES src/wireframes.cpp src/cylinder_lines.cpp src/tree_lines.cpp src/contact_lines.cpp src/collider_show.cpp
  PUBLIC_DEPS fw_collision glm::glm
  PRIVATE_DEPS fw_base fw_tasks)
target_include_directories(fw_debug_lines PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

# fw::debug: the GPU half (ColliderLines): one LINE_LIST pipeline (shaders/debug/lines.*), one
# host-visible buffer per frame in flight, one draw; and the Debugger, which feeds a ColliderShow
# from a fw::world::World and draws it with the Overlay pass. Built where the Vulkan modules are.
if(TARGET fw_gpu)
  fw_add_module(debug
    SOURCES src/collider_lines.cpp src/debugger.cpp
    PUBLIC_DEPS fw_debug_lines fw_world fw_scene fw_gpu fw_core glm::glm
    PRIVATE_DEPS fw_base)
  add_dependencies(fw_debug testbed_shaders)
endif()
