// fw::scene: the course's scene JSON (assets, models, textures, instances grouped by technique)
// plus camera, lights and render settings, loaded into plain data that both the Vulkan renderer
// and the CPU shading reference consume. No Vulkan here.
//
// CONTRACT (shared by scene, render, oracle/cpu_shading, testbed; extend, do not break).
// Conventions: metres, degrees, right-handed, +Y up. An instance's world matrix is either
// "matrix" (16 numbers, column-major as glm stores it) or
//   world = T(translate) * Ry(eulerAngles.y) * Rx(eulerAngles.x) * Rz(eulerAngles.z) * S(scale)
// (the course's order). Relative paths resolve against the scene file's folder.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fw/base/error.hpp"
#include "fw/collision/collider.hpp"
#include "fw/scene/mesh.hpp"

namespace fw::scene {

/// A scene that failed to load: `problems` holds every problem found, each naming the file, the
/// JSON path (e.g. /instances/0/elements/2/translate) and what was expected; what() joins them.
struct SceneError : fw::Error {
  SceneError(std::string message, std::vector<std::string> problems);
  std::vector<std::string> problems;
};

/// A model's collider: a real fw::collision value in the model's local space (the shape of
/// docs/formats.md, decoded by the shape codec; a fitted OBB's frame is its world matrix), ready to be
/// placed per instance with placed().
struct ModelCollider {
  collision::Collider shape;  ///< local space; shape.world places it inside the model
  bool visible = false;       ///< draw its wireframe in the debugger (the collider's "visible")
  bool fitted = false;        ///< a box or hull was fitted to the mesh ("AABB"/"OBB"/"HULL", no params or points)

  /// The collider of one instance: shape with world = instanceWorld * shape.world.
  [[nodiscard]] collision::Collider placed(const glm::mat4& instanceWorld) const {
    collision::Collider c = shape;
    c.world = instanceWorld * shape.world;
    return c;
  }
};

struct Model {
  std::string id;
  std::string vertexDescriptor;  ///< the course's "VD" name (informational)
  std::filesystem::path file;    ///< resolved path of the OBJ/glTF file
  MeshFormat format = MeshFormat::Obj;
  std::string node;                       ///< glTF mesh name or index, for models taken from an asset
  MeshData mesh;                          ///< loaded at scene-load time
  std::optional<ModelCollider> collider;  ///< "collider", if any
};

struct Texture {
  std::string id;
  std::filesystem::path file;
  bool srgb = true;  ///< course "format": "C" (colour, sRGB) or "D" (linear data)
};

/// What an instance's collider does in the collision step (the instance's "role", docs/formats.md):
/// a static never moves by itself and is tested only against movers; a mover (the player) is tested
/// against every other collider; a trigger reports contacts with movers but never blocks them.
enum class InstanceRole : std::uint8_t { Static, Mover, Trigger };

/// The JSON name of a role: "static", "mover" or "trigger".
[[nodiscard]] std::string_view instanceRoleName(InstanceRole role);
/// The role of a JSON name (exact, lower case); nullopt if unknown.
[[nodiscard]] std::optional<InstanceRole> parseInstanceRole(std::string_view name);

struct Instance {
  std::string id;
  std::string model;                  ///< Model::id
  std::vector<std::string> textures;  ///< Texture::id, first = albedo
  glm::mat4 world{1.0f};
  glm::vec3 color{1.0f};                     ///< albedo multiplier ("color", default white)
  float specular = 0.5f;                     ///< specular intensity, the G-buffer albedo alpha ("specular")
  float shininess = 32.0f;                   ///< Blinn-Phong exponent ("shininess")
  InstanceRole role = InstanceRole::Static;  ///< its collider's role in the collision step ("role")
};

struct Technique {
  std::string name;  ///< the course's "technique" (pipeline) name
  std::vector<Instance> instances;
};

/// A camera's orthonormal basis, in double (the rows of its right-handed look-at view).
struct CameraBasis {
  glm::dvec3 forward{0.0, 0.0, -1.0};  ///< normalize(target - position)
  glm::dvec3 right{1.0, 0.0, 0.0};     ///< normalize(forward x up)
  glm::dvec3 up{0.0, 1.0, 0.0};        ///< right x forward
};

struct Camera {
  glm::vec3 position{0.0f, 2.0f, 6.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovYDegrees = 60.0f;
  float nearPlane = 0.1f;
  float farPlane = 100.0f;
  /// Right-handed look-at view matrix.
  [[nodiscard]] glm::mat4 view() const;
  /// Forward, right and up from position, target and up, computed in double.
  [[nodiscard]] CameraBasis basis() const;
  /// Vulkan clip space: Y down, depth 0..1.
  [[nodiscard]] glm::mat4 projection(float aspect) const;
};

/// Point light with a finite radius; the shading formula is in shaders/include/lighting.glsl.
struct PointLight {
  glm::vec3 position{0.0f};
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  float radius = 10.0f;
};

struct Lights {
  glm::vec3 ambient{0.05f};
  std::vector<PointLight> points;
};

struct RenderSettings {
  std::string mode = "forward";    ///< one of renderModeNames()
  std::string view = "composite";  ///< one of viewNames()
  glm::vec3 clearColor{0.1f, 0.1f, 0.12f};
  std::uint32_t width = 800;
  std::uint32_t height = 600;
};

// The names of the render modes (docs/render-modes.md) and frame views (docs/rendering.md), read
// by the Vulkan renderer, the CPU shading reference and the commands alike (neither of the two
// renderers owns them).

/// Every render mode, in the order of docs/render-modes.md: forward, deferred, deferred-subpass,
/// deferred-volumes, deferred-tiled, deferred-clustered.
[[nodiscard]] const std::vector<std::string>& renderModeNames();
/// Every frame view, in the order of the shaders' kView* constants (forward_interface.glsl):
/// composite, albedo, normal, position, depth, specular.
[[nodiscard]] const std::vector<std::string>& viewNames();
/// The position of `name` in viewNames(); throws fw::Error "unknown view '<name>': expected
/// composite|albedo|...|specular" otherwise.
[[nodiscard]] std::size_t viewIndex(std::string_view name);

struct Scene {
  std::filesystem::path file;
  std::vector<Model> models;
  std::vector<Texture> textures;
  std::vector<Technique> techniques;
  Camera camera;
  Lights lights;
  RenderSettings render;
  /// Non-fatal remarks, each "FILE: /json/path: what": every unknown key (ignored), with a
  /// "did you mean" for a likely typo of a known one ("eulerAngle").
  std::vector<std::string> warnings;

  [[nodiscard]] const Model& model(const std::string& id) const;      ///< throws fw::Error if unknown
  [[nodiscard]] const Texture& texture(const std::string& id) const;  ///< throws fw::Error if unknown
  [[nodiscard]] std::size_t instanceCount() const;                    ///< instances over all techniques
};

/// An axis-aligned box in world space.
struct Bounds {
  glm::vec3 min{0.0f};  ///< the smallest x, y, z
  glm::vec3 max{0.0f};  ///< the largest x, y, z
};

/// The scene's bounds: the world AABB of every instance's mesh vertices (world * vertex, in double,
/// rounded to float), over all techniques; all zero for a scene without vertices. The position view
/// maps it to colours (shaders/include/position_view.glsl), on the GPU and in the CPU reference.
[[nodiscard]] Bounds sceneBounds(const Scene& scene);

/// Loads and validates; throws SceneError listing every problem (never crashes on bad input).
/// Limits: files up to 64 MiB, JSON nesting up to 64 levels, transform/camera numbers |x| <= 1e6.
/// Unknown keys are ignored (course files carry extra keys) and each is reported in Scene::warnings
/// (commands with --strict refuse them).
[[nodiscard]] Scene loadScene(const std::filesystem::path& file);

/// The same checks on JSON text already in memory; `file` names it in messages and is the folder
/// relative paths resolve against.
[[nodiscard]] Scene loadSceneFromText(const std::string& text, const std::filesystem::path& file);

}  // namespace fw::scene
