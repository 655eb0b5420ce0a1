// fw::MeshData: an indexed triangle mesh as plain data. The scene loader fills it (OBJ, glTF, our
// primitive generator); the GPU Model uploads it; the CPU reference and collider fitting read it.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace fw {

/// Indexed triangle list; normals and uvs have one entry per position (the loaders generate flat
/// normals and zero uvs when a file has none).
struct MeshData {
  std::vector<glm::vec3> positions;    ///< object space
  std::vector<glm::vec3> normals;      ///< unit length, one per position
  std::vector<glm::vec2> uvs;          ///< glTF convention: origin top-left
  std::vector<std::uint32_t> indices;  ///< three per triangle, counter-clockwise = front
};

}  // namespace fw
