// Mesh loaders: OBJ through tinyobjloader, glTF 2.0 (.gltf/.glb) through tinygltf. Both return an
// indexed triangle list with one normal and one uv per position; every error names the file.
#include "fw/scene/mesh.hpp"

#include <tiny_gltf.h>
#include <tiny_obj_loader.h>

#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

#include "fw/base/error.hpp"

namespace fw::scene {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw fw::Error(file.string() + ": " + what);
}

void checkFile(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) fail(file, "file not found");
  if (!std::filesystem::is_regular_file(status)) fail(file, "not a regular file");
}

/// Flat normal of triangle (a, b, c); +Y for a degenerate triangle.
glm::vec3 faceNormal(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float len = glm::length(n);
  return len > 0.0f && std::isfinite(len) ? n / len : glm::vec3{0.0f, 1.0f, 0.0f};
}

/// Common checks on a finished mesh: triangles present, indices in range, finite positions.
void validate(const std::filesystem::path& file, const MeshData& m) {
  if (m.indices.empty()) fail(file, "no triangles");
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const glm::vec3 p = m.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      fail(file, "vertex " + std::to_string(i) + " has a NaN or infinite position");
    }
  }
}

/// Replaces (not just fills) the normals of a mesh that has none: every triangle gets its own three
/// vertices with the face normal, so shading is flat.
MeshData flatShaded(const std::vector<glm::vec3>& positions, const std::vector<glm::vec2>& uvs,
                    const std::vector<std::uint32_t>& indices) {
  MeshData out;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::vec3 n = faceNormal(positions[indices[t]], positions[indices[t + 1]], positions[indices[t + 2]]);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = indices[t + static_cast<std::size_t>(k)];
      out.positions.push_back(positions[i]);
      out.normals.push_back(n);
      out.uvs.push_back(uvs.empty() ? glm::vec2{0.0f} : uvs[i]);
      out.indices.push_back(static_cast<std::uint32_t>(out.indices.size()));
    }
  }
  return out;
}

// ---------------------------------------------------------------- OBJ

MeshData loadObj(const std::filesystem::path& file) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = file.parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file.string(), config)) {
    fail(file, "OBJ parse error: " + (reader.Error().empty() ? std::string("unknown") : reader.Error()));
  }
  const auto& attrib = reader.GetAttrib();
  const std::size_t nv = attrib.vertices.size() / 3, nn = attrib.normals.size() / 3, nt = attrib.texcoords.size() / 2;
  MeshData m;
  std::map<std::tuple<int, int, int>, std::uint32_t> unique;  // (position, normal, uv) -> vertex
  std::size_t triangle = 0;
  for (const auto& shape : reader.GetShapes()) {
    const auto& ids = shape.mesh.indices;
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t count = shape.mesh.num_face_vertices[f];
      if (offset + count > ids.size()) fail(file, "face " + std::to_string(f) + " is truncated");
      if (count != 3) {  // lines or points left after triangulation: not part of a triangle mesh
        offset += count;
        continue;
      }
      bool hasNormals = true;
      for (std::size_t k = 0; k < 3; ++k) hasNormals = hasNormals && ids[offset + k].normal_index >= 0;
      std::uint32_t corner[3];
      for (std::size_t k = 0; k < 3; ++k) {
        const tinyobj::index_t& id = ids[offset + k];
        if (id.vertex_index < 0 || static_cast<std::size_t>(id.vertex_index) >= nv) {
          fail(file, "face " + std::to_string(f) + " uses vertex index " + std::to_string(id.vertex_index + 1) +
                         ", out of range (the file has " + std::to_string(nv) + " vertices)");
        }
        if (id.normal_index >= 0 && static_cast<std::size_t>(id.normal_index) >= nn) {
          fail(file, "face " + std::to_string(f) + " uses normal index " + std::to_string(id.normal_index + 1) +
                         ", out of range (the file has " + std::to_string(nn) + " normals)");
        }
        if (id.texcoord_index >= 0 && static_cast<std::size_t>(id.texcoord_index) >= nt) {
          fail(file, "face " + std::to_string(f) + " uses uv index " + std::to_string(id.texcoord_index + 1) +
                         ", out of range (the file has " + std::to_string(nt) + " uvs)");
        }
        // A corner without a normal gets a vertex of its own (flat normal, filled in below).
        const int normalKey = hasNormals ? id.normal_index : -2 - static_cast<int>(triangle);
        const auto key = std::make_tuple(id.vertex_index, normalKey, id.texcoord_index);
        auto [it, inserted] = unique.try_emplace(key, static_cast<std::uint32_t>(m.positions.size()));
        if (inserted) {
          const auto v = static_cast<std::size_t>(id.vertex_index);
          m.positions.emplace_back(attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]);
          if (hasNormals) {
            const auto n = static_cast<std::size_t>(id.normal_index);
            m.normals.emplace_back(attrib.normals[3 * n], attrib.normals[3 * n + 1], attrib.normals[3 * n + 2]);
          } else {
            m.normals.emplace_back(0.0f);
          }
          if (id.texcoord_index >= 0) {
            const auto t = static_cast<std::size_t>(id.texcoord_index);
            m.uvs.emplace_back(attrib.texcoords[2 * t], 1.0f - attrib.texcoords[2 * t + 1]);  // OBJ v points up
          } else {
            m.uvs.emplace_back(0.0f);
          }
        }
        corner[k] = it->second;
      }
      if (!hasNormals) {
        const glm::vec3 n = faceNormal(m.positions[corner[0]], m.positions[corner[1]], m.positions[corner[2]]);
        for (std::uint32_t c : corner) m.normals[c] = n;
      }
      m.indices.insert(m.indices.end(), {corner[0], corner[1], corner[2]});
      offset += count;
      ++triangle;
    }
  }
  validate(file, m);
  return m;
}

// ---------------------------------------------------------------- glTF

/// Bounds-checked view of one accessor's elements.
struct AccessorView {
  const std::uint8_t* data = nullptr;
  std::size_t count = 0;
  std::size_t stride = 0;
  int componentType = 0;
  int type = 0;
  bool normalized = false;
};

AccessorView viewAccessor(const std::filesystem::path& file, const tinygltf::Model& model, int index,
                          const std::string& what) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    fail(file, what + ": accessor " + std::to_string(index) + " does not exist (the file has " +
                   std::to_string(model.accessors.size()) + ")");
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  if (a.sparse.isSparse) fail(file, what + ": sparse accessors are not supported");
  if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model.bufferViews.size()) {
    fail(file, what + ": accessor " + std::to_string(index) + " has no valid bufferView");
  }
  const tinygltf::BufferView& bv = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= model.buffers.size()) {
    fail(file, what + ": bufferView " + std::to_string(a.bufferView) + " has no valid buffer");
  }
  const tinygltf::Buffer& buf = model.buffers[static_cast<std::size_t>(bv.buffer)];
  const int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  if (componentSize <= 0 || components <= 0)
    fail(file, what + ": accessor " + std::to_string(index) + " has an unknown type");
  const std::size_t elementSize = static_cast<std::size_t>(componentSize) * static_cast<std::size_t>(components);
  AccessorView v;
  v.count = a.count;
  v.stride = bv.byteStride != 0 ? bv.byteStride : elementSize;
  v.componentType = a.componentType;
  v.type = a.type;
  v.normalized = a.normalized;
  if (v.stride < elementSize || v.stride > 4096) fail(file, what + ": bufferView stride is out of range");
  if (v.count > (std::size_t{1} << 32))
    fail(file, what + ": accessor " + std::to_string(index) + " count is too large");
  // Every byte the accessor reads must lie inside its view, and the view inside its buffer.
  if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset) {
    fail(file, what + ": bufferView " + std::to_string(a.bufferView) + " runs past the end of its buffer");
  }
  if (v.count > 0) {
    if (a.byteOffset > bv.byteLength)
      fail(file, what + ": accessor " + std::to_string(index) + " starts past its bufferView");
    const std::size_t lastByte = a.byteOffset + v.stride * (v.count - 1) + elementSize;
    if (lastByte > bv.byteLength) {
      fail(file, what + ": accessor " + std::to_string(index) + " runs past the end of its bufferView");
    }
  }
  v.data = buf.data.data() + bv.byteOffset + a.byteOffset;
  return v;
}

template <typename T>
T readScalar(const std::uint8_t* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

std::vector<float> readFloats(const std::filesystem::path& file, const AccessorView& v, int components,
                              const std::string& what) {
  if (v.type != (components == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC2)) {
    fail(file, what + " must be a VEC" + std::to_string(components) + " accessor");
  }
  std::vector<float> out;
  out.reserve(v.count * static_cast<std::size_t>(components));
  for (std::size_t i = 0; i < v.count; ++i) {
    const std::uint8_t* p = v.data + i * v.stride;
    for (int c = 0; c < components; ++c) {
      switch (v.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: out.push_back(readScalar<float>(p + 4 * c)); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          if (!v.normalized) fail(file, what + ": integer components must be normalized");
          out.push_back(static_cast<float>(p[c]) / 255.0f);
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
          if (!v.normalized) fail(file, what + ": integer components must be normalized");
          out.push_back(static_cast<float>(readScalar<std::uint16_t>(p + 2 * c)) / 65535.0f);
          break;
        default: fail(file, what + ": unsupported component type " + std::to_string(v.componentType));
      }
    }
  }
  return out;
}

/// Appends one triangle primitive to `out`.
void appendPrimitive(const std::filesystem::path& file, const tinygltf::Model& model, const tinygltf::Primitive& prim,
                     const std::string& where, MeshData& out) {
  auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) fail(file, where + " has no POSITION attribute");
  const AccessorView pv = viewAccessor(file, model, pos->second, where + " POSITION");
  if (pv.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) fail(file, where + " POSITION must be float");
  const std::vector<float> p = readFloats(file, pv, 3, where + " POSITION");
  std::vector<glm::vec3> positions(pv.count), normals;
  std::vector<glm::vec2> uvs;
  for (std::size_t i = 0; i < pv.count; ++i) positions[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
  if (auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
    const AccessorView nv = viewAccessor(file, model, it->second, where + " NORMAL");
    if (nv.count != pv.count) fail(file, where + " NORMAL count differs from POSITION count");
    const std::vector<float> n = readFloats(file, nv, 3, where + " NORMAL");
    for (std::size_t i = 0; i < nv.count; ++i) normals.emplace_back(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
  }
  if (auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
    const AccessorView tv = viewAccessor(file, model, it->second, where + " TEXCOORD_0");
    if (tv.count != pv.count) fail(file, where + " TEXCOORD_0 count differs from POSITION count");
    const std::vector<float> t = readFloats(file, tv, 2, where + " TEXCOORD_0");
    for (std::size_t i = 0; i < tv.count; ++i) uvs.emplace_back(t[2 * i], t[2 * i + 1]);
  }
  std::vector<std::uint32_t> indices;
  if (prim.indices >= 0) {
    const AccessorView iv = viewAccessor(file, model, prim.indices, where + " indices");
    if (iv.type != TINYGLTF_TYPE_SCALAR) fail(file, where + " indices must be SCALAR");
    indices.reserve(iv.count);
    for (std::size_t i = 0; i < iv.count; ++i) {
      const std::uint8_t* q = iv.data + i * iv.stride;
      switch (iv.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: indices.push_back(q[0]); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: indices.push_back(readScalar<std::uint16_t>(q)); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: indices.push_back(readScalar<std::uint32_t>(q)); break;
        default: fail(file, where + " indices have unsupported component type " + std::to_string(iv.componentType));
      }
    }
  } else {
    for (std::size_t i = 0; i < pv.count; ++i) indices.push_back(static_cast<std::uint32_t>(i));
  }
  if (indices.size() % 3 != 0)
    fail(file, where + " has " + std::to_string(indices.size()) + " indices, not a multiple of 3");
  for (std::size_t i = 0; i < indices.size(); ++i) {
    if (indices[i] >= pv.count) {
      fail(file, where + " index " + std::to_string(i) + " is " + std::to_string(indices[i]) + ", out of range (" +
                     std::to_string(pv.count) + " vertices)");
    }
  }
  MeshData part;
  if (normals.empty()) {
    part = flatShaded(positions, uvs, indices);
  } else {
    part.positions = std::move(positions);
    part.normals = std::move(normals);
    part.uvs = uvs.empty() ? std::vector<glm::vec2>(part.positions.size(), glm::vec2{0.0f}) : std::move(uvs);
    part.indices = std::move(indices);
  }
  const auto offset = static_cast<std::uint32_t>(out.positions.size());
  out.positions.insert(out.positions.end(), part.positions.begin(), part.positions.end());
  out.normals.insert(out.normals.end(), part.normals.begin(), part.normals.end());
  out.uvs.insert(out.uvs.end(), part.uvs.begin(), part.uvs.end());
  for (std::uint32_t i : part.indices) out.indices.push_back(i + offset);
}

/// Image decoding is the GPU module's job; the mesh loader skips embedded images.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

MeshData loadGltf(const std::filesystem::path& file, const std::string& node) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skipImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = file.extension() == ".glb" || file.extension() == ".GLB";
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, file.string())
                         : loader.LoadASCIIFromFile(&model, &err, &warn, file.string());
  if (!ok) fail(file, "glTF parse error: " + (err.empty() ? std::string("unknown") : err));
  std::vector<std::size_t> selected;
  if (node.empty()) {
    for (std::size_t i = 0; i < model.meshes.size(); ++i) selected.push_back(i);
  } else {
    for (std::size_t i = 0; i < model.meshes.size() && selected.empty(); ++i) {
      if (model.meshes[i].name == node) selected.push_back(i);
    }
    for (std::size_t i = 0; i < model.nodes.size() && selected.empty(); ++i) {  // a node's name also selects its mesh
      const int mesh = model.nodes[i].mesh;
      if (model.nodes[i].name == node && mesh >= 0 && static_cast<std::size_t>(mesh) < model.meshes.size()) {
        selected.push_back(static_cast<std::size_t>(mesh));
      }
    }
    if (selected.empty() && node.find_first_not_of("0123456789") == std::string::npos && node.size() < 10) {
      const std::size_t index = std::stoul(node);
      if (index < model.meshes.size()) selected.push_back(index);
    }
    if (selected.empty()) {
      std::string names;
      for (std::size_t i = 0; i < model.meshes.size(); ++i) {
        names +=
            (i ? ", " : "") + (model.meshes[i].name.empty() ? std::to_string(i) : "\"" + model.meshes[i].name + "\"");
      }
      fail(file, "no mesh named \"" + node + "\" (meshes: " + (names.empty() ? std::string("none") : names) + ")");
    }
  }
  MeshData m;
  for (std::size_t mi : selected) {
    const auto& mesh = model.meshes[mi];
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const auto& prim = mesh.primitives[pi];
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;  // points, lines, strips: skipped
      appendPrimitive(file, model, prim, "mesh " + std::to_string(mi) + " primitive " + std::to_string(pi), m);
    }
  }
  validate(file, m);
  return m;
}

}  // namespace

MeshData loadMesh(const std::filesystem::path& file, MeshFormat format, const std::string& node) {
  checkFile(file);
  return format == MeshFormat::Obj ? loadObj(file) : loadGltf(file, node);
}

}  // namespace fw::scene
