# fw::scene: the JSON scene loader, the OBJ/glTF mesh loaders, our primitive mesh generator and a
# PNG writer. No Vulkan: it builds and tests without a GPU. Colliders are fw::collision values
# decoded by its shape codec; the sections read JSON through fw::json.
fw_add_module(scene
  SOURCES src/scene.cpp src/scene_parse.cpp src/scene_assets.cpp src/scene_frame.cpp src/image_info.cpp
          src/mesh.cpp src/primitives.cpp src/png.cpp
  PUBLIC_DEPS fw_base fw_collision glm::glm
  PRIVATE_DEPS fw_json nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader testbed_stb)
