# fw::scene: the JSON scene loader, the OBJ/glTF mesh loaders, our primitive mesh generator and a
# PNG writer. No Vulkan: it builds and tests without a GPU. Colliders are fw::collision values
# decoded by its shape codec; the sections read JSON through fw::json.
add_library(fw_scene
  src/scene.cpp
  src/scene_parse.cpp
  src/scene_assets.cpp
  src/scene_frame.cpp
  src/image_info.cpp
  src/mesh.cpp
  src/primitives.cpp
  src/png.cpp)
add_library(fw::scene ALIAS fw_scene)
target_include_directories(fw_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fw_scene
  PUBLIC fw_base fw_collision glm::glm
  PRIVATE fw_json testbed_warnings nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader testbed_stb)
