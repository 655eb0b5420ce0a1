// Triangle meshes as plain data, and their loaders (OBJ through tinyobjloader, glTF 2.0 through
// tinygltf). Shared by the GPU Model wrapper, the CPU reference and collider fitting.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fw::scene {

enum class MeshFormat { Obj, Gltf };

/// Indexed triangle list; normals and uvs have one entry per position (generated when missing:
/// flat normals, zero uvs).
struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> uvs;
  std::vector<std::uint32_t> indices;
};

/// Loads one mesh; `node` selects a glTF mesh by name or index (empty: all meshes, merged).
/// Throws fw::Error naming the file and what is wrong.
[[nodiscard]] MeshData loadMesh(const std::filesystem::path& file, MeshFormat format, const std::string& node = {});

}  // namespace fw::scene
