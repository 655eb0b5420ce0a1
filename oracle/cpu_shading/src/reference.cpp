// The CPU shading reference: geometry (transform, clip, snap, cull), binning into 16x16 tiles, then
// per tile rasterisation, depth test, attribute interpolation, G-buffer rounding and lighting, on
// hardware_concurrency() threads. The steps and the Vulkan rule behind each are listed in
// reference.hpp; this file follows that order.
#include "oracle/cpu_shading/reference.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <thread>

#include "fw/base/error.hpp"
#include "texture.hpp"

namespace oracle::cpu_shading {

// ---- small conversions ----

double srgbEncode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

double srgbDecode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

double roundToHalf(double v) {
  if (!std::isfinite(v) || v == 0.0) return v;
  const double a = std::abs(v);
  // A half has 10 fraction bits; normal numbers from 2^-14, subnormals in steps of 2^-24.
  int exponent = 0;
  std::frexp(a, &exponent);  // a = m 2^exponent, m in [0.5, 1)
  const int e = std::max(exponent - 1, -14);
  const double quantum = std::ldexp(1.0, e - 10);
  const double r = std::nearbyint(a / quantum) * quantum;  // the default rounding mode: to nearest even
  if (r > 65504.0) return std::copysign(std::numeric_limits<double>::infinity(), v);
  return std::copysign(r, v);
}

std::uint8_t unorm8(double v) {
  if (!(v > 0.0)) return 0;  // NaN too
  if (v >= 1.0) return 255;
  return static_cast<std::uint8_t>(std::lround(v * 255.0));
}

std::uint8_t alternativeUnorm8(double v) {
  const std::uint8_t k = unorm8(v);
  if (!(v > 0.0) || v >= 1.0) return k;
  const double x = v * 255.0, below = std::floor(x);
  if (std::abs(x - below - 0.5) >= kUnormAmbiguity) return k;
  return static_cast<std::uint8_t>(double(k) == below ? k + 1 : k - 1);
}

// ---- views ----

// The names are the scene's (fw::scene::viewNames), in the enum's order.
const std::vector<std::string>& viewNames() { return fw::scene::viewNames(); }

View parseView(std::string_view name) { return static_cast<View>(fw::scene::viewIndex(name)); }

std::string_view viewName(View view) { return viewNames().at(static_cast<std::size_t>(view)); }

// ---- camera ----

CameraFrame CameraFrame::make(const fw::scene::Camera& camera, std::uint32_t width, std::uint32_t height) {
  CameraFrame c;
  c.width = width;
  c.height = height;
  c.position = glm::dvec3(camera.position);
  c.nearPlane = camera.nearPlane;
  c.farPlane = camera.farPlane;
  const glm::dvec3 eye(camera.position), target(camera.target), up(camera.up);
  const glm::dvec3 f = glm::normalize(target - eye);
  const glm::dvec3 s = glm::normalize(glm::cross(f, up));
  const glm::dvec3 u = glm::cross(s, f);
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
        throw fw::Error("cpu_shading: the camera gives no finite view/projection (position equal to target, up "
                        "parallel to the view direction, or a degenerate fovY/near/far)");
      }
    }
  }
  return c;
}

glm::dvec3 CameraFrame::framebufferPosition(glm::dvec3 world) const {
  const glm::dvec4 c = clipFromWorld() * glm::dvec4(world, 1.0);
  return {(c.x / c.w + 1.0) * 0.5 * width, (c.y / c.w + 1.0) * 0.5 * height, c.z / c.w};
}

namespace {

constexpr int kTile = 16;               // tile size in pixels (binning and light culling)
constexpr double kGuardBand = 4.0;      // |x|, |y| <= 4 w after clipping
constexpr double kSubPixel = 256.0;     // 8 sub-pixel bits
constexpr double kLightMargin = 1e-9;   // relative slack of the conservative tile light test

// What is interpolated across a triangle: world position, world normal (not normalised), uv.
struct Attributes {
  glm::dvec3 position{0.0};
  glm::dvec3 normal{0.0};
  glm::dvec2 uv{0.0};
};

Attributes lerp(const Attributes& a, const Attributes& b, double t) {
  return {a.position + t * (b.position - a.position), a.normal + t * (b.normal - a.normal), a.uv + t * (b.uv - a.uv)};
}

struct ClipVertex {
  glm::dvec4 clip{0.0};
  Attributes attributes;
};

// A triangle after clipping, snapping and culling, oriented so that its doubled area is positive.
struct ScreenTriangle {
  std::int64_t x[3], y[3];  // framebuffer coordinates in 1/256 pixel (coverage)
  double fx[3], fy[3];      // the same, unsnapped (attribute interpolation)
  double z[3];              // z_f
  double invW[3];           // 1 / w_c
  Attributes attributes[3];
  std::int64_t area2;       // edge function of the third vertex against the first edge, > 0
  std::uint32_t material;   // index into the material table
  int minX, minY, maxX, maxY;  // covered pixel range (inclusive), inside the framebuffer
};

struct Material {
  const LinearTexture* texture = nullptr;
  glm::dvec3 color{1.0};
  double specular = 0.5;
  double shininess = 32.0;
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
      +[](const glm::dvec4& c) { return c.z; },                    // near: z_f >= 0
      +[](const glm::dvec4& c) { return c.w - c.z; },              // far:  z_f <= 1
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

std::int64_t edge(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t px,
                  std::int64_t py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// The top-left rule for an edge a -> b of a triangle with positive doubled area (y down): a left
// edge runs upward, a top edge is horizontal and runs toward +x.
bool topLeft(std::int64_t dx, std::int64_t dy) { return dy < 0 || (dy == 0 && dx > 0); }

// Transforms, clips, snaps and culls one instance's triangles (appended to `out` in index order).
void instanceTriangles(const fw::MeshData& mesh, const glm::dmat4& world, const CameraFrame& cam,
                       std::uint32_t material, std::vector<ScreenTriangle>& out) {
  const glm::dmat4 clipFromWorld = cam.clipFromWorld();
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
  // DESIGN.md's mirror rule: a negative determinant flips the winding, so it flips what is front.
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

// Runs job(i) for i in [0, count) on `threads` threads; rethrows the first exception.
template <class Job>
void parallelFor(std::size_t count, unsigned threads, Job job) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex errorMutex;
  auto worker = [&] {
    try {
      for (std::size_t i = next++; i < count; i = next++) job(i);
    } catch (...) {
      std::lock_guard lock(errorMutex);
      if (!error) error = std::current_exception();
      next = count;
    }
  };
  std::vector<std::thread> pool;
  const unsigned n = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(count, 1))));
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

// lighting.glsl's colour = ambient * albedo + sum_L c * attenuation * (diffuse + specular), in double.
glm::dvec3 shade(const fw::scene::Lights& lights, const std::vector<std::uint32_t>& lightList, glm::dvec3 x,
                 glm::dvec3 N, glm::dvec3 V, glm::dvec3 albedo, double ks, double n) {
  glm::dvec3 colour = glm::dvec3(lights.ambient) * albedo;
  for (std::uint32_t li : lightList) {
    const fw::scene::PointLight& L = lights.points[li];
    const glm::dvec3 toLight = glm::dvec3(L.position) - x;
    const double d = glm::length(toLight);
    if (d < 1e-6) continue;  // on the point: Ldir undefined, the formula gives nothing
    const double q = d / double(L.radius);
    const double q2 = q * q;
    const double w = std::clamp(1.0 - q2 * q2, 0.0, 1.0);
    const double window = w * w;
    if (window == 0.0) continue;  // exactly zero: the whole term is zero
    const glm::dvec3 Ldir = toLight / d;
    const double attenuation = double(L.intensity) * window / (1.0 + d * d);
    const double cosine = std::max(glm::dot(N, Ldir), 0.0);
    const glm::dvec3 diffuse = albedo * cosine;
    double specular = 0.0;
    if (cosine > 0.0) {
      const glm::dvec3 sum = Ldir + V;
      const double len = glm::length(sum);
      if (len > 0.0) specular = ks * std::pow(std::max(glm::dot(N, sum / len), 0.0), n) * cosine;
    }
    colour += glm::dvec3(L.color) * attenuation * (diffuse + glm::dvec3(specular));
  }
  return colour;
}

// The linear albedo a G-buffer albedo texel holds: its RGBA8 UNORM bytes / 255 (step 10).
glm::dvec3 storedAlbedo(const std::array<std::uint8_t, 4>& texel) {
  return glm::dvec3(texel[0], texel[1], texel[2]) / 255.0;
}

// Squared distance from p to the box [lo, hi].
double boxDistance2(glm::dvec3 p, glm::dvec3 lo, glm::dvec3 hi) {
  const glm::dvec3 d = glm::max(glm::max(lo - p, p - hi), glm::dvec3(0.0));
  return glm::dot(d, d);
}

}  // namespace

Frame renderReference(const fw::scene::Scene& scene, const Options& options) {
  if (options.width == 0 || options.height == 0 || options.width > 16384 || options.height > 16384) {
    throw fw::Error("cpu_shading: image size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                    " is out of range (1..16384)");
  }
  const unsigned threads = options.threads != 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  Frame frame;
  frame.width = options.width;
  frame.height = options.height;
  frame.options = options;
  frame.camera = CameraFrame::make(scene.camera, options.width, options.height);
  frame.clearColor = glm::dvec3(scene.render.clearColor);
  frame.bounds = fw::scene::sceneBounds(scene);
  const CameraFrame& cam = frame.camera;

  // Materials and textures (each texture decoded once).
  std::map<std::string, LinearTexture> textures;
  const LinearTexture white = LinearTexture::white();
  struct Draw {
    const fw::MeshData* mesh;
    glm::dmat4 world;
  };
  std::vector<Draw> draws;
  std::vector<Material> materials;
  for (const fw::scene::Technique& technique : scene.techniques) {
    for (const fw::scene::Instance& inst : technique.instances) {
      const fw::scene::Model& model = scene.model(inst.model);
      const fw::MeshData& m = model.mesh;
      if (m.normals.size() != m.positions.size() || m.uvs.size() != m.positions.size()) {
        throw fw::Error("cpu_shading: model '" + model.id + "' has " + std::to_string(m.positions.size()) +
                        " positions but " + std::to_string(m.normals.size()) + " normals and " +
                        std::to_string(m.uvs.size()) + " uvs (expected one of each per position)");
      }
      for (std::uint32_t i : m.indices) {
        if (i >= m.positions.size()) {
          throw fw::Error("cpu_shading: model '" + model.id + "' has index " + std::to_string(i) + " beyond its " +
                          std::to_string(m.positions.size()) + " vertices");
        }
      }
      Material mat;
      if (!inst.textures.empty()) {
        const fw::scene::Texture& t = scene.texture(inst.textures.front());
        auto it = textures.find(t.id);
        if (it == textures.end()) it = textures.emplace(t.id, LinearTexture::load(t.file, t.srgb)).first;
        mat.texture = &it->second;
      } else {
        mat.texture = &white;
      }
      mat.color = glm::dvec3(inst.color);
      mat.specular = inst.specular;
      mat.shininess = inst.shininess;
      materials.push_back(mat);
      draws.push_back({&m, glm::dmat4(inst.world)});
    }
  }

  // Geometry, in parallel over instances; the concatenation keeps draw order.
  std::vector<std::vector<ScreenTriangle>> perDraw(draws.size());
  parallelFor(draws.size(), threads, [&](std::size_t i) {
    instanceTriangles(*draws[i].mesh, draws[i].world, cam, static_cast<std::uint32_t>(i), perDraw[i]);
  });
  std::vector<ScreenTriangle> triangles;
  for (auto& v : perDraw) triangles.insert(triangles.end(), v.begin(), v.end());
  perDraw.clear();
  frame.trianglesDrawn = triangles.size();

  // Binning into tiles, in triangle order.
  const int W = static_cast<int>(options.width), H = static_cast<int>(options.height);
  const int tilesX = (W + kTile - 1) / kTile, tilesY = (H + kTile - 1) / kTile;
  std::vector<std::vector<std::uint32_t>> bins(static_cast<std::size_t>(tilesX) * tilesY);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const ScreenTriangle& s = triangles[t];
    for (int ty = s.minY / kTile; ty <= s.maxY / kTile; ++ty) {
      for (int tx = s.minX / kTile; tx <= s.maxX / kTile; ++tx) {
        bins[static_cast<std::size_t>(ty) * tilesX + tx].push_back(static_cast<std::uint32_t>(t));
      }
    }
  }

  const std::size_t pixels = std::size_t{options.width} * options.height;
  frame.coverage.assign(pixels, 0);
  frame.worldPosition.assign(pixels, glm::dvec3(0.0));
  frame.normal.assign(pixels, glm::dvec3(0.0));
  frame.albedo.assign(pixels, glm::dvec3(0.0));
  frame.specular.assign(pixels, 0.0);
  frame.shininess.assign(pixels, 0.0);
  if (options.lighting) frame.linear.assign(pixels, frame.clearColor);
  if (options.lighting && options.fromGBuffer) frame.linearAlternative.assign(pixels, frame.clearColor);
  GBuffer& g = frame.gbuffer;
  g.width = options.width;
  g.height = options.height;
  g.position.assign(pixels, glm::vec4(0.0f));
  g.normal.assign(pixels, glm::vec4(0.0f));
  g.albedo.assign(pixels, {0, 0, 0, 0});
  g.albedoAlternative.assign(pixels, {0, 0, 0, 0});
  g.depth.assign(pixels, 1.0f);

  parallelFor(bins.size(), threads, [&](std::size_t tileIndex) {
    const int tx = static_cast<int>(tileIndex % tilesX), ty = static_cast<int>(tileIndex / tilesX);
    const int x0 = tx * kTile, y0 = ty * kTile;
    const int x1 = std::min(W, x0 + kTile) - 1, y1 = std::min(H, y0 + kTile) - 1;
    float depth[kTile * kTile];
    std::int32_t fragment[kTile * kTile];  // triangle index, -1: none
    double bary[kTile * kTile][3];         // screen-space barycentrics of the fragment
    std::fill(std::begin(depth), std::end(depth), 1.0f);
    std::fill(std::begin(fragment), std::end(fragment), -1);

    // Rasterise and depth-test, triangles in draw order.
    for (std::uint32_t t : bins[tileIndex]) {
      const ScreenTriangle& s = triangles[t];
      const int ax = std::max(s.minX, x0), bx = std::min(s.maxX, x1);
      const int ay = std::max(s.minY, y0), by = std::min(s.maxY, y1);
      const bool tl0 = topLeft(s.x[2] - s.x[1], s.y[2] - s.y[1]);  // edge 1 -> 2 (opposite vertex 0)
      const bool tl1 = topLeft(s.x[0] - s.x[2], s.y[0] - s.y[2]);  // edge 2 -> 0
      const bool tl2 = topLeft(s.x[1] - s.x[0], s.y[1] - s.y[0]);  // edge 0 -> 1
      // Barycentrics for interpolation from the unsnapped positions (as lavapipe's setup does);
      // coverage above uses the snapped ones.
      const double invArea =
          1.0 / ((s.fx[1] - s.fx[0]) * (s.fy[2] - s.fy[0]) - (s.fy[1] - s.fy[0]) * (s.fx[2] - s.fx[0]));
      auto bary0 = [&](double px, double py, int a, int b) {
        return (s.fx[b] - s.fx[a]) * (py - s.fy[a]) - (s.fy[b] - s.fy[a]) * (px - s.fx[a]);
      };
      for (int y = ay; y <= by; ++y) {
        const std::int64_t py = 256 * std::int64_t{y} + 128;
        for (int x = ax; x <= bx; ++x) {
          const std::int64_t px = 256 * std::int64_t{x} + 128;
          const std::int64_t e0 = edge(s.x[1], s.y[1], s.x[2], s.y[2], px, py);
          const std::int64_t e1 = edge(s.x[2], s.y[2], s.x[0], s.y[0], px, py);
          const std::int64_t e2 = edge(s.x[0], s.y[0], s.x[1], s.y[1], px, py);
          if (e0 < 0 || e1 < 0 || e2 < 0) continue;
          if ((e0 == 0 && !tl0) || (e1 == 0 && !tl1) || (e2 == 0 && !tl2)) continue;
          const double cx = x + 0.5, cy = y + 0.5;
          const double l0 = bary0(cx, cy, 1, 2) * invArea, l1 = bary0(cx, cy, 2, 0) * invArea;
          const double l2 = 1.0 - l0 - l1;
          const float z = static_cast<float>(std::clamp(l0 * s.z[0] + l1 * s.z[1] + l2 * s.z[2], 0.0, 1.0));
          const int local = (y - y0) * kTile + (x - x0);
          if (!(z < depth[local])) continue;  // VK_COMPARE_OP_LESS against the D32 value
          depth[local] = z;
          fragment[local] = static_cast<std::int32_t>(t);
          bary[local][0] = l0, bary[local][1] = l1, bary[local][2] = l2;
        }
      }
    }

    // Interpolate, texture, fill the G-buffer.
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const int local = (y - y0) * kTile + (x - x0);
        if (fragment[local] < 0) continue;
        const ScreenTriangle& s = triangles[static_cast<std::size_t>(fragment[local])];
        const Material& mat = materials[s.material];
        double mu[3], sum = 0.0;
        for (int k = 0; k < 3; ++k) sum += mu[k] = bary[local][k] * s.invW[k];
        Attributes a;
        for (int k = 0; k < 3; ++k) {
          const double m = mu[k] / sum;
          a.position += m * s.attributes[k].position;
          a.normal += m * s.attributes[k].normal;
          a.uv += m * s.attributes[k].uv;
        }
        const std::size_t p = static_cast<std::size_t>(y) * options.width + static_cast<std::size_t>(x);
        const glm::dvec3 N = glm::normalize(a.normal);
        const glm::dvec3 albedo = mat.texture->sample(a.uv) * mat.color;
        frame.coverage[p] = 1;
        frame.worldPosition[p] = a.position;
        frame.normal[p] = N;
        frame.albedo[p] = albedo;
        frame.specular[p] = mat.specular;
        frame.shininess[p] = mat.shininess;
        g.position[p] = glm::vec4(roundToHalf(a.position.x), roundToHalf(a.position.y), roundToHalf(a.position.z), 1.0f);
        g.normal[p] = glm::vec4(roundToHalf(N.x), roundToHalf(N.y), roundToHalf(N.z), roundToHalf(mat.shininess));
        g.albedo[p] = {unorm8(albedo.r), unorm8(albedo.g), unorm8(albedo.b), unorm8(mat.specular)};
        g.albedoAlternative[p] = {alternativeUnorm8(albedo.r), alternativeUnorm8(albedo.g), alternativeUnorm8(albedo.b),
                                  alternativeUnorm8(mat.specular)};
        g.depth[p] = depth[local];
        const glm::dvec3 x3 = options.fromGBuffer ? glm::dvec3(g.position[p]) : a.position;
        lo = glm::min(lo, x3);
        hi = glm::max(hi, x3);
      }
    }
    if (!options.lighting || !(lo.x <= hi.x)) return;

    // The tile's lights: those that can reach its box of shaded points (conservatively).
    std::vector<std::uint32_t> lightList;
    for (std::size_t li = 0; li < scene.lights.points.size(); ++li) {
      const fw::scene::PointLight& L = scene.lights.points[li];
      const double r = L.radius;
      if (!options.cullLights || boxDistance2(glm::dvec3(L.position), lo, hi) <= r * r * (1.0 + kLightMargin)) {
        lightList.push_back(static_cast<std::uint32_t>(li));
      }
    }
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * options.width + static_cast<std::size_t>(x);
        if (!frame.coverage[p]) continue;
        glm::dvec3 xs, N, albedo;
        double ks, n;
        if (options.fromGBuffer) {
          xs = glm::dvec3(g.position[p]);
          N = glm::dvec3(g.normal[p]);
          albedo = storedAlbedo(g.albedo[p]);
          ks = g.albedo[p][3] / 255.0;
          n = g.normal[p].w;
        } else {
          xs = frame.worldPosition[p];
          N = frame.normal[p];
          albedo = frame.albedo[p];
          ks = frame.specular[p];
          n = frame.shininess[p];
        }
        const glm::dvec3 V = glm::normalize(cam.position - xs);
        frame.linear[p] = shade(scene.lights, lightList, xs, N, V, albedo, ks, n);
        if (options.fromGBuffer) {
          const std::array<std::uint8_t, 4>& other = g.albedoAlternative[p];
          frame.linearAlternative[p] = other == g.albedo[p] ? frame.linear[p]
                                                            : shade(scene.lights, lightList, xs, N, V, storedAlbedo(other),
                                                                    other[3] / 255.0, n);
        }
      }
    }
  });
  return frame;
}

Image8 viewImage(const Frame& frame, View view, bool alternative) {
  if (view == View::Composite && frame.linear.empty()) {
    throw fw::Error("cpu_shading: the composite view needs a frame rendered with Options::lighting");
  }
  Image8 img{frame.width, frame.height, {}};
  const std::size_t pixels = std::size_t{frame.width} * frame.height;
  img.rgba.resize(pixels * 4);
  const glm::u8vec3 clear = clearColor8(glm::vec3(frame.clearColor));
  const bool fromG = frame.options.fromGBuffer;
  const GBuffer& g = frame.gbuffer;
  const bool other = alternative && fromG;
  const std::vector<std::array<std::uint8_t, 4>>& bytes = other ? g.albedoAlternative : g.albedo;
  const std::vector<glm::dvec3>& lit = other && !frame.linearAlternative.empty() ? frame.linearAlternative : frame.linear;
  const CameraFrame& cam = frame.camera;
  for (std::size_t p = 0; p < pixels; ++p) {
    std::uint8_t* out = &img.rgba[4 * p];
    out[3] = 255;
    if (!frame.coverage[p]) {
      out[0] = clear.r, out[1] = clear.g, out[2] = clear.b;
      continue;
    }
    glm::dvec3 c(0.0);
    bool encode = false;  // colours are sRGB-encoded, data views linear
    switch (view) {
      case View::Composite:
        c = lit[p];
        encode = true;
        break;
      case View::Albedo:
        c = fromG ? storedAlbedo(bytes[p]) : frame.albedo[p];
        encode = true;
        break;
      case View::Normal:
        c = (fromG ? glm::dvec3(g.normal[p]) : frame.normal[p]) * 0.5 + 0.5;
        break;
      case View::Position: {
        const glm::dvec3 x = fromG ? glm::dvec3(g.position[p]) : frame.worldPosition[p];
        const glm::dvec3 lo(frame.bounds.min), extent = glm::dvec3(frame.bounds.max) - lo;
        for (int k = 0; k < 3; ++k) c[k] = extent[k] > 0.0 ? (x[k] - lo[k]) / extent[k] : 0.5;
        break;
      }
      case View::Depth: {
        const glm::dvec3 x = fromG ? glm::dvec3(g.position[p]) : frame.worldPosition[p];
        const double zView = -(cam.view * glm::dvec4(x, 1.0)).z;
        c = glm::dvec3((zView - cam.nearPlane) / (cam.farPlane - cam.nearPlane));
        break;
      }
      case View::Specular:
        c = glm::dvec3(bytes[p][3] / 255.0);
        break;
    }
    for (int k = 0; k < 3; ++k) out[k] = unorm8(encode ? srgbEncode(c[k]) : c[k]);
  }
  return img;
}

}  // namespace oracle::cpu_shading
