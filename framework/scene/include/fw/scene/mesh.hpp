// The mesh loaders (OBJ through tinyobjloader, glTF 2.0 through
// tinygltf). Shared by the GPU Model wrapper, the CPU reference and collider fitting.
#pragma once

#include "fw/base/mesh_data.hpp"

#include <filesystem>
#include <string>

namespace fw::scene {

enum class MeshFormat { Obj, Gltf };

/// Loads one mesh; `node` selects a glTF mesh by name or index (empty: all meshes, merged).
/// Throws fw::Error naming the file and what is wrong.
[[nodiscard]] MeshData loadMesh(const std::filesystem::path& file, MeshFormat format, const std::string& node = {});

}  // namespace fw::scene
