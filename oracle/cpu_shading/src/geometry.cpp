// The CPU shading reference's geometry, steps 1-5 of reference.hpp: its own camera matrices,
// vertex transform, homogeneous clipping, the viewport with 8-bit sub-pixel snapping, and culling.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fw/base/error.hpp"
#include "stages.hpp"

namespace oracle::cpu_shading {

// ---- camera ----

ReferenceCamera ReferenceCamera::make(const fw::scene::Camera& camera, std::uint32_t width, std::uint32_t height) {
  ReferenceCamera c;
  c.width = width;
  c.height = height;
  c.position = glm::dvec3(camera.position);
  c.nearPlane = camera.nearPlane;
  c.farPlane = camera.farPlane;
  const glm::dvec3 eye(camera.position);
  const fw::scene::CameraBasis basis = camera.basis();
  const glm::dvec3 &f = basis.forward, &s = basis.right, &u = basis.up;
  // glm matrices are indexed [column][row]: row 0 = s, row 1 = u, row 2 = -f, then the translation.
  glm::dmat4 v(1.0);
  for (int i = 0; i < 3; ++i) {
    v[i][0] = s[i];
    v[i][1] = u[i];
    v[i][2] = -f[i];
  }
  v[3][0] = -glm::dot(s, eye);
  v[3][1] = -glm::dot(u, eye);
  v[3][2] = glm::dot(f, eye);
  c.view = v;

  const double t = std::tan(double(camera.fovYDegrees) * 3.14159265358979323846 / 360.0);
  const double a = double(width) / double(height);
  const double n = camera.nearPlane, F = camera.farPlane;
  glm::dmat4 p(0.0);
  p[0][0] = 1.0 / (a * t);
  p[1][1] = -1.0 / t;
  p[2][2] = F / (n - F);
  p[3][2] = F * n / (n - F);
  p[2][3] = -1.0;
  c.projection = p;
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      if (!std::isfinite(c.view[col][row]) || !std::isfinite(c.projection[col][row])) {
        throw fw::Error(
            "cpu_shading: the camera gives no finite view/projection (position equal to target, up "
            "parallel to the view direction, or a degenerate fovY/near/far)");
      }
    }
  }
  return c;
}

glm::dvec3 ReferenceCamera::framebufferPosition(glm::dvec3 world) const {
  const glm::dvec4 c = clipFromWorld() * glm::dvec4(world, 1.0);
  return {(c.x / c.w + 1.0) * 0.5 * width, (c.y / c.w + 1.0) * 0.5 * height, c.z / c.w};
}

// ---- clipping, viewport, culling ----

namespace {

constexpr double kGuardBand = 4.0;   // |x|, |y| <= 4 w after clipping
constexpr double kSubPixel = 256.0;  // 8 sub-pixel bits

Attributes lerp(const Attributes& a, const Attributes& b, double t) {
  return {a.position + t * (b.position - a.position), a.normal + t * (b.normal - a.normal), a.uv + t * (b.uv - a.uv)};
}

struct ClipVertex {
  glm::dvec4 clip{0.0};
  Attributes attributes;
};

// Sutherland-Hodgman against one plane, dist(v) >= 0 inside. The crossing point is always computed
// from the inside vertex toward the outside one, so that two triangles sharing an edge get the same
// point (no cracks along a clipped shared edge).
template <class DistanceFn>
int clipAgainst(const ClipVertex* in, int count, ClipVertex* out, DistanceFn dist) {
  int n = 0;
  for (int i = 0; i < count; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % count];
    const double da = dist(a.clip), db = dist(b.clip);
    if (da >= 0) out[n++] = a;
    if ((da >= 0) != (db >= 0)) {
      const ClipVertex& inside = da >= 0 ? a : b;
      const ClipVertex& outside = da >= 0 ? b : a;
      const double di = da >= 0 ? da : db, dout = da >= 0 ? db : da;
      const double t = di / (di - dout);
      out[n++] = {inside.clip + t * (outside.clip - inside.clip), lerp(inside.attributes, outside.attributes, t)};
    }
  }
  return n;
}

// Clips one triangle to 0 <= z <= w and the guard band; returns the polygon's vertex count (0 if gone).
int clipTriangle(ClipVertex (&poly)[16], int count) {
  ClipVertex scratch[16];
  ClipVertex* a = poly;
  ClipVertex* b = scratch;
  const auto planes = {
      +[](const glm::dvec4& c) { return c.z; },        // near: z_f >= 0
      +[](const glm::dvec4& c) { return c.w - c.z; },  // far:  z_f <= 1
      +[](const glm::dvec4& c) { return kGuardBand * c.w - c.x; },
      +[](const glm::dvec4& c) { return kGuardBand * c.w + c.x; },
      +[](const glm::dvec4& c) { return kGuardBand * c.w - c.y; },
      +[](const glm::dvec4& c) { return kGuardBand * c.w + c.y; },
  };
  for (auto plane : planes) {
    count = clipAgainst(a, count, b, plane);
    std::swap(a, b);
    if (count < 3) return 0;
  }
  if (a != poly) std::copy(a, a + count, poly);
  return count;
}

}  // namespace

void instanceTriangles(const fw::MeshData& mesh, const glm::dmat4& world, const ReferenceCamera& cam,
                       std::uint32_t material, std::vector<ScreenTriangle>& out) {
  const glm::dmat4 clipFromWorld = cam.clipFromWorld();
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
  // The mirror rule (docs/rendering.md): a negative determinant flips the winding, so it flips what is front.
  const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;
  const double W = cam.width, H = cam.height;
  std::vector<ClipVertex> vertices(mesh.positions.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const glm::dvec4 p = world * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0);
    vertices[i].attributes = {glm::dvec3(p), normalMatrix * glm::dvec3(mesh.normals[i]), glm::dvec2(mesh.uvs[i])};
    vertices[i].clip = clipFromWorld * p;
  }
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    ClipVertex poly[16];
    for (int k = 0; k < 3; ++k) poly[k] = vertices[mesh.indices[t + k]];
    const int count = clipTriangle(poly, 3);
    if (count < 3) continue;
    std::int64_t sx[16], sy[16];
    double fx[16], fy[16], sz[16], invW[16];
    for (int k = 0; k < count; ++k) {
      const glm::dvec4& c = poly[k].clip;
      invW[k] = 1.0 / c.w;
      fx[k] = (c.x * invW[k] + 1.0) * 0.5 * W;
      fy[k] = (c.y * invW[k] + 1.0) * 0.5 * H;
      sx[k] = std::llround(fx[k] * kSubPixel);
      sy[k] = std::llround(fy[k] * kSubPixel);
      sz[k] = std::clamp(c.z * invW[k], 0.0, 1.0);
    }
    for (int k = 1; k + 1 < count; ++k) {  // the clipped polygon as a fan
      int idx[3] = {0, k, k + 1};
      const std::int64_t area2 = edge(sx[0], sy[0], sx[k], sy[k], sx[k + 1], sy[k + 1]);
      // Vulkan's a = -area2 / 2 (y down); a > 0 is front-facing for counter-clockwise fronts.
      const bool front = mirrored ? area2 > 0 : area2 < 0;
      if (area2 == 0 || !front) continue;
      if (area2 < 0) std::swap(idx[1], idx[2]);
      ScreenTriangle s;
      std::int64_t minX = std::numeric_limits<std::int64_t>::max(), minY = minX, maxX = -minX, maxY = -minX;
      for (int j = 0; j < 3; ++j) {
        const int v = idx[j];
        s.x[j] = sx[v];
        s.y[j] = sy[v];
        s.fx[j] = fx[v];
        s.fy[j] = fy[v];
        s.z[j] = sz[v];
        s.invW[j] = invW[v];
        s.attributes[j] = poly[v].attributes;
        minX = std::min(minX, sx[v]), maxX = std::max(maxX, sx[v]);
        minY = std::min(minY, sy[v]), maxY = std::max(maxY, sy[v]);
      }
      s.area2 = std::abs(area2);
      s.material = material;
      // Pixels whose centre 256 px + 128 lies in [min, max].
      auto first = [](std::int64_t lo) { return static_cast<int>(std::max<std::int64_t>(0, (lo - 128 + 255) >> 8)); };
      auto last = [](std::int64_t hi, std::int64_t size) {
        return static_cast<int>(std::min<std::int64_t>(size - 1, (hi - 128) >> 8));
      };
      s.minX = first(minX), s.maxX = last(maxX, cam.width);
      s.minY = first(minY), s.maxY = last(maxY, cam.height);
      if (s.minX > s.maxX || s.minY > s.maxY) continue;
      out.push_back(s);
    }
  }
}

}  // namespace oracle::cpu_shading
