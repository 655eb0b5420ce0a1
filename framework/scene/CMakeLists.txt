# fw::scene: the JSON scene loader, the OBJ/glTF mesh loaders, our primitive mesh generator and a
# PNG writer. No Vulkan: it builds and tests without a GPU.
add_library(fw_scene
  src/scene.cpp
  src/scene_parse.cpp
  src/mesh.cpp
  src/primitives.cpp
  src/png.cpp)
add_library(fw::scene ALIAS fw_scene)
target_include_directories(fw_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fw_scene
  PUBLIC fw_base glm::glm
  PRIVATE testbed_warnings nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader testbed_stb)
# Collider shorthand fitting ("collider": "AABB"/"OBB") comes from fw::collision when it is built.
if(TARGET fw_collision)
  target_link_libraries(fw_scene PUBLIC fw_collision)
  target_compile_definitions(fw_scene PRIVATE FW_SCENE_HAS_COLLISION=1)
else()
  target_compile_definitions(fw_scene PRIVATE FW_SCENE_HAS_COLLISION=0)
  message(STATUS "fw_scene: fw_collision not found, collider fitting uses the local min/max fallback")
endif()
