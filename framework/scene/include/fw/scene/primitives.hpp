// Our own primitive meshes (cube, UV sphere, torus, cylinder, cone, capsule, plane, the course
// framework's composite BVH model, a point marker), the colliders test's irregular ones (a monkey
// head, a pyramid, a torus knot) and writers for OBJ and glTF 2.0.
// `testbed make-assets` writes them to scenes/assets/; tests use them as the independent source of
// the shipped files.
//
// Conventions: +Y up, counter-clockwise front faces seen from outside, uv origin at the top-left
// (glTF's convention; the OBJ writer/loader flip v, since OBJ's v points up).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "fw/scene/mesh.hpp"

namespace fw::scene {

/// A mesh with the name it gets in a glTF file (and the OBJ file stem).
struct NamedMesh {
  std::string name;
  MeshData mesh;
};

/// Axis-aligned box [lo, hi], 24 vertices with flat normals, uvs 0..1 per face.
[[nodiscard]] MeshData makeBox(glm::vec3 lo, glm::vec3 hi);
/// UV sphere of radius 1 around the origin: `segments` around Y, `rings` from pole to pole.
[[nodiscard]] MeshData makeSphere(int segments = 32, int rings = 16);
/// Torus around Y: ring radius `major`, tube radius `minor`.
[[nodiscard]] MeshData makeTorus(float major = 0.75f, float minor = 0.25f, int segments = 32, int sides = 16);
/// Capped cylinder of radius 1, y in [-1, 1].
[[nodiscard]] MeshData makeCylinder(int segments = 32);
/// Cone: base radius 1 at y = -1, apex at y = 1, with a base cap.
[[nodiscard]] MeshData makeCone(int segments = 32);
/// Capsule around Y: segment from (0,-halfLength,0) to (0,halfLength,0), radius `radius`.
[[nodiscard]] MeshData makeCapsule(float radius = 0.5f, float halfLength = 0.5f, int segments = 32, int rings = 8);
/// Square in the XZ plane at y = 0, [-1, 1]^2, normal +Y.
[[nodiscard]] MeshData makePlane();
/// Small octahedron (radius 0.1) marking a point collider.
[[nodiscard]] MeshData makePointMarker();
/// The four boxes of the course framework's BVH model (its Scene Integration example): a large
/// central block and three smaller ones.
[[nodiscard]] std::vector<std::pair<glm::vec3, glm::vec3>> compositeBoxes();
/// The composite BVH model: compositeBoxes() merged into one mesh.
[[nodiscard]] MeshData makeComposite();
/// A monkey-head-like irregular closed mesh: a sphere around the origin whose radius is raised by
/// a muzzle, a brow, a crown and a chin and lowered by two eye sockets of different sizes
/// (non-convex, not mirror-symmetric), plus two flattened-sphere ears on its sides; fixed numbers,
/// the same mesh on every run. About [-1.2, 1.2] x [-1, 1] x [-1, 1.3].
[[nodiscard]] MeshData makeMonkeyHead(int segments = 48, int rings = 24);
/// Square pyramid: base [-1, 1]^2 at y = -1, apex (0, 1, 0), flat normals.
[[nodiscard]] MeshData makePyramid();
/// A (p, q) torus knot: a tube of radius `tube` around the knot drawn on a torus of radii 0.75 and
/// 0.25 around Y (a closed, non-convex tube).
[[nodiscard]] MeshData makeTorusKnot(int p = 2, int q = 3, int segments = 160, int sides = 12, float tube = 0.12f);
/// The meshes the colliders test adds to the standard ones, with their file name stems: monkey,
/// pyramid, knot.
[[nodiscard]] std::vector<NamedMesh> colliderTestPrimitives();
/// The standard primitives with their file name stems: cube, sphere, torus, cylinder, cone, capsule,
/// plane, composite, point.
[[nodiscard]] std::vector<NamedMesh> standardPrimitives();

/// Appends `b` to `a` (indices offset).
void appendMesh(MeshData& a, const MeshData& b);

/// Writes a Wavefront OBJ (v, vt, vn, f; floats round-trip exactly); throws fw::Error.
void writeObj(const std::filesystem::path& file, const MeshData& mesh, const std::string& name = "mesh");
/// Writes glTF 2.0 with one mesh (and one node) per entry: `.glb` binary, otherwise `.gltf` with the
/// buffer embedded as base64. Throws fw::Error.
void writeGltf(const std::filesystem::path& file, const std::vector<NamedMesh>& meshes);

}  // namespace fw::scene
