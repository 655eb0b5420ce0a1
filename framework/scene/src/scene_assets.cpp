// fw::scene sections that load files: "assets", "models" (meshes and colliders), "textures".
#include "image_info.hpp"
#include "scene_reader.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/fit.hpp"
#include "fw/collision/shape_json.hpp"

#include <algorithm>

namespace fw::scene::detail {

namespace {

/// The most children one bvh node of a scene may have (a scene's hierarchy is hand-made; a larger
/// one is a generated file that has lost its structure).
constexpr std::size_t kMaxChildren = 65536;

/// A model's "collider": a SHAPE decoded by the shape codec (fw/collision/shape_json.hpp) with the
/// scene's rules (coordinates |x| <= 1e6, a bvh at most 16 levels deep and with "children", at most
/// kMaxChildren per node, boxes without params or given as "AABB"/"OBB" fitted to the mesh, which must
/// have vertices), plus the scene's own key "visible" (on the collider object; children may repeat it,
/// it must then be a boolean).
std::optional<ModelCollider> parseCollider(SceneReader& p, const Json& v, const std::string& path,
                                           const MeshData* mesh) {
  ModelCollider out;
  collision::ShapeOptions options;
  options.maxMagnitude = 1e6;
  options.maxDepth = 16;
  options.bvhNeedsChildren = true;
  options.fitBox = [&](collision::ShapeType type) -> std::optional<collision::Collider> {
    if (mesh == nullptr || mesh->positions.empty()) {  // the mesh's own problem is reported at /models/N/model
      p.problem(path, std::string("expected a mesh to fit the ") +
                          (type == collision::ShapeType::Aabb  ? "AABB"
                           : type == collision::ShapeType::Obb ? "OBB"
                                                               : "HULL") +
                          " to, got a model without vertices");
      return std::nullopt;
    }
    if (type == collision::ShapeType::Hull) {  // the convex hull of the mesh's vertices (qhull)
      try {
        collision::Collider hull = collision::Collider::convexHull(mesh->positions);
        out.fitted = true;
        return hull;
      } catch (const fw::Error& e) {
        p.problem(path,
                  std::string("expected a mesh whose vertices span a solid to fit the HULL to, got: ") + e.what());
        return std::nullopt;
      }
    }
    out.fitted = true;
    const collision::FittedBox box =
        type == collision::ShapeType::Aabb ? collision::fitAABB(mesh->positions) : collision::fitOBB(mesh->positions);
    return type == collision::ShapeType::Aabb ? collision::Collider::aabb(box.min, box.max, box.frame)
                                              : collision::Collider::obb(box.min, box.max, box.frame);
  };
  const auto checkNode = [&](const Json& node, const fw::json::Path& at) {
    p.warnUnknown(node, at, {"type", "visible", "params", "children", "world", "points"});
    if (auto it = node.find("visible"); it != node.end()) (void)p.boolean(*it, at / "visible");
    if (auto it = node.find("children"); it != node.end() && it->is_array() && it->size() > kMaxChildren) {
      p.problem(at / "children", "expected at most " + std::to_string(kMaxChildren) +
                                     " children in one BVH node, got " + std::to_string(it->size()));
    }
  };
  auto shape = collision::readShape(p, v, path, options, checkNode);
  if (!shape) return std::nullopt;
  out.shape = std::move(*shape);
  if (v.is_object()) {
    if (auto it = v.find("visible"); it != v.end()) out.visible = it->get<bool>();
  }
  return out;
}

std::optional<MeshFormat> meshFormat(SceneReader& p, const std::string& value, const std::string& path, bool allowAsset,
                                     bool& isAsset) {
  const std::string f = lower(value);
  isAsset = false;
  if (f == "obj") return MeshFormat::Obj;
  if (f == "gltf" || f == "glb") return MeshFormat::Gltf;
  if (f == "asset" && allowAsset) {
    isAsset = true;
    return MeshFormat::Gltf;
  }
  if (f == "mgcg") {
    p.problem(path, "the course's encrypted MGCG container is not supported; convert the model to glTF or OBJ");
    return std::nullopt;
  }
  p.problem(path, std::string("expected \"OBJ\", \"GLTF\"") + (allowAsset ? " or \"ASSET\"" : "") + ", got \"" + value +
                      "\"");
  return std::nullopt;
}

}  // namespace

std::map<std::string, AssetDef> parseAssets(SceneReader& p, const Json& root) {
  std::map<std::string, AssetDef> assets;
  std::map<std::string, std::string> seen;
  forEachObject(p, p.array(root, "assets", "", false), "/assets", "an asset object {\"id\", \"file\", \"format\"}",
                {"id", "file", "format"}, [&](const Json& a, const std::string& path) {
                  auto id = p.string(a, "id", path, true);
                  auto file = p.string(a, "file", path, true);
                  auto format = p.string(a, "format", path, false);
                  if (id) claimId(p, seen, *id, child(path, "id"), "asset");
                  AssetDef def;
                  bool isAsset = false;
                  if (format) {
                    auto f = meshFormat(p, *format, child(path, "format"), false, isAsset);
                    if (!f) return;
                    def.format = *f;
                  } else if (file) {
                    def.format = lower(std::filesystem::path(*file).extension().string()) == ".obj" ? MeshFormat::Obj
                                                                                                    : MeshFormat::Gltf;
                  }
                  if (!id || !file) return;
                  def.file = p.resolve(*file);
                  def.fileOk = p.checkFile(def.file, child(path, "file"));
                  assets.emplace(*id, def);
                });
  return assets;
}

void parseModels(SceneReader& p, const Json& root, const std::map<std::string, AssetDef>& assets, Scene& scene) {
  std::map<std::string, std::string> seen;
  std::vector<std::string> assetIds;
  for (const auto& [id, a] : assets) assetIds.push_back(id);
  forEachObject(
      p, p.array(root, "models", "", true), "/models", "a model object {\"id\", \"VD\", \"model\", \"format\"}",
      {"id", "VD", "model", "format", "node", "collider"}, [&](const Json& m, const std::string& path) {
        Model model;
        auto id = p.string(m, "id", path, true);
        if (id) claimId(p, seen, *id, child(path, "id"), "model");
        if (auto vd = p.string(m, "VD", path, false)) model.vertexDescriptor = *vd;
        auto file = p.string(m, "model", path, true);
        auto format = p.string(m, "format", path, false);
        if (const Json* node = p.member(m, "node", path, false, "a mesh name or index")) {
          if (node->is_string())
            model.node = node->get<std::string>();
          else if (node->is_number_unsigned())
            model.node = std::to_string(node->get<std::uint64_t>());
          else
            p.expected(child(path, "node"), "a mesh name (string) or index (integer >= 0)", node);
        }
        bool isAsset = false;
        bool fileOk = false;
        if (format) {
          if (auto f = meshFormat(p, *format, child(path, "format"), true, isAsset)) model.format = *f;
        } else if (file) {
          model.format =
              lower(std::filesystem::path(*file).extension().string()) == ".obj" ? MeshFormat::Obj : MeshFormat::Gltf;
        }
        if (file && isAsset) {
          auto it = assets.find(*file);
          if (it == assets.end()) {
            p.problem(child(path, "model"),
                      "unknown asset id \"" + *file + "\" (known assets: " + listIds(assetIds) + ")");
          } else {
            model.file = it->second.file;
            model.format = it->second.format;
            fileOk = it->second.fileOk;  // a missing asset file is reported once, at /assets
          }
        } else if (file && format) {
          model.file = p.resolve(*file);
          fileOk = p.checkFile(model.file, child(path, "model"));
        } else if (file) {
          model.file = p.resolve(*file);
          fileOk = p.checkFile(model.file, child(path, "model"));
        }
        if (fileOk) {
          try {
            model.mesh = loadMesh(model.file, model.format, model.node);
          } catch (const std::exception& e) {
            p.problem(child(path, "model"), e.what());
          }
        }
        if (const Json* c = p.member(m, "collider", path, false, "a collider")) {
          const MeshData* mesh = model.mesh.positions.empty() ? nullptr : &model.mesh;
          try {
            model.collider = parseCollider(p, *c, child(path, "collider"), mesh);
          } catch (const std::exception& e) {  // fitting rejects NaN/Inf vertices
            p.problem(child(path, "collider"), std::string("cannot fit the collider: ") + e.what());
          }
        }
        if (id) {
          model.id = *id;
          scene.models.push_back(std::move(model));
        }
      });
}

void parseTextures(SceneReader& p, const Json& root, Scene& scene) {
  std::map<std::string, std::string> seen;
  forEachObject(
      p, p.array(root, "textures", "", false), "/textures", "a texture object {\"id\", \"texture\", \"format\"}",
      {"id", "texture", "format"}, [&](const Json& t, const std::string& path) {
        Texture tex;
        auto id = p.string(t, "id", path, true);
        if (id) claimId(p, seen, *id, child(path, "id"), "texture");
        if (auto file = p.string(t, "texture", path, true)) {
          tex.file = p.resolve(*file);
          if (p.checkFile(tex.file, child(path, "texture"))) {
            // A corrupt image is a scene error now, not a render-time one: stb_image reads its header.
            const ImageInfo info = imageInfo(tex.file);
            if (!info.ok) {
              p.problem(child(path, "texture"), "expected an image stb_image can read (PNG, JPEG, ...), got " +
                                                    tex.file.string() + " (" + info.reason + ")");
            }
          }
        }
        if (auto format = p.string(t, "format", path, false)) {
          if (*format == "C" || *format == "c")
            tex.srgb = true;
          else if (*format == "D" || *format == "d")
            tex.srgb = false;
          else
            p.problem(child(path, "format"),
                      "expected \"C\" (colour, sRGB) or \"D\" (linear data), got \"" + *format + "\"");
        }
        if (id) {
          tex.id = *id;
          scene.textures.push_back(std::move(tex));
        }
      });
}

}  // namespace fw::scene::detail
