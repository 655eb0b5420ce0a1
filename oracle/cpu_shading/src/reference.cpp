// The CPU shading reference's driver and its per-tile stages, in the order of reference.hpp: the
// materials, the geometry of every instance (geometry.cpp, steps 1-5), binning into 16x16 tiles,
// then per tile rasterisation and depth test, interpolation and G-buffer rounding, the tile's
// lights and the lighting (steps 6-11), on hardware_concurrency() threads.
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
#include "stages.hpp"
#include "texture.hpp"

namespace oracle::cpu_shading {
namespace {

constexpr int kTile = 16;              // tile size in pixels (binning and light culling)
constexpr double kLightMargin = 1e-9;  // relative slack of the conservative tile light test

// An instance's material: its first texture (white when it has none), colour, specular, shininess.
struct Material {
  const LinearTexture* texture = nullptr;
  glm::dvec3 color{1.0};
  double specular = 0.5;
  double shininess = 32.0;
};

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

// Squared distance from p to the box [lo, hi].
double boxDistance2(glm::dvec3 p, glm::dvec3 lo, glm::dvec3 hi) {
  const glm::dvec3 d = glm::max(glm::max(lo - p, p - hi), glm::dvec3(0.0));
  return glm::dot(d, d);
}

// ---- materials ----

void checkMesh(const fw::scene::Model& model) {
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
}

// The scene's instances in draw order (technique by technique), each with its material; every
// texture decoded once. Not copyable: the materials point into it.
struct DrawList {
  struct Draw {
    const fw::MeshData* mesh;
    glm::dmat4 world;
  };
  std::map<std::string, LinearTexture> textures;
  const LinearTexture white = LinearTexture::white();
  std::vector<Draw> draws;
  std::vector<Material> materials;

  explicit DrawList(const fw::scene::Scene& scene) {
    for (const fw::scene::Technique& technique : scene.techniques) {
      for (const fw::scene::Instance& inst : technique.instances) {
        const fw::scene::Model& model = scene.model(inst.model);
        checkMesh(model);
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
        draws.push_back({&model.mesh, glm::dmat4(inst.world)});
      }
    }
  }
  DrawList(const DrawList&) = delete;
  DrawList& operator=(const DrawList&) = delete;
};

// ---- geometry and binning ----

// Every instance's screen triangles, in parallel over instances; the concatenation keeps draw order.
std::vector<ScreenTriangle> screenTriangles(const DrawList& list, const ReferenceCamera& cam, unsigned threads) {
  std::vector<std::vector<ScreenTriangle>> perDraw(list.draws.size());
  parallelFor(list.draws.size(), threads, [&](std::size_t i) {
    instanceTriangles(*list.draws[i].mesh, list.draws[i].world, cam, static_cast<std::uint32_t>(i), perDraw[i]);
  });
  std::vector<ScreenTriangle> triangles;
  for (auto& v : perDraw) triangles.insert(triangles.end(), v.begin(), v.end());
  return triangles;
}

// The framebuffer's 16x16 tiles, each with the triangles that touch it, in triangle order.
struct TileGrid {
  int width = 0, height = 0;  // the framebuffer's size in pixels
  int tilesX = 0, tilesY = 0;
  std::vector<std::vector<std::uint32_t>> bins;  // triangle indices, per tile, rows of tiles top first
};

TileGrid binTriangles(const std::vector<ScreenTriangle>& triangles, std::uint32_t width, std::uint32_t height) {
  TileGrid grid;
  grid.width = static_cast<int>(width), grid.height = static_cast<int>(height);
  grid.tilesX = (grid.width + kTile - 1) / kTile, grid.tilesY = (grid.height + kTile - 1) / kTile;
  grid.bins.resize(static_cast<std::size_t>(grid.tilesX) * grid.tilesY);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const ScreenTriangle& s = triangles[t];
    for (int ty = s.minY / kTile; ty <= s.maxY / kTile; ++ty) {
      for (int tx = s.minX / kTile; tx <= s.maxX / kTile; ++tx) {
        grid.bins[static_cast<std::size_t>(ty) * grid.tilesX + tx].push_back(static_cast<std::uint32_t>(t));
      }
    }
  }
  return grid;
}

// ---- the reference image's buffers ----

// The image before any triangle: its header, and every buffer at its clear value.
ReferenceImage clearedImage(const fw::scene::Scene& scene, const Options& options) {
  ReferenceImage image;
  image.width = options.width;
  image.height = options.height;
  image.options = options;
  image.camera = ReferenceCamera::make(scene.camera, options.width, options.height);
  image.clearColor = glm::dvec3(scene.render.clearColor);
  image.bounds = fw::scene::sceneBounds(scene);
  return image;
}

void clearBuffers(ReferenceImage& image) {
  const Options& options = image.options;
  const std::size_t pixels = std::size_t{options.width} * options.height;
  image.coverage.assign(pixels, 0);
  image.worldPosition.assign(pixels, glm::dvec3(0.0));
  image.normal.assign(pixels, glm::dvec3(0.0));
  image.albedo.assign(pixels, glm::dvec3(0.0));
  image.specular.assign(pixels, 0.0);
  image.shininess.assign(pixels, 0.0);
  if (options.lighting) image.linear.assign(pixels, image.clearColor);
  GBuffer& g = image.gbuffer;
  g.width = options.width;
  g.height = options.height;
  g.position.assign(pixels, glm::vec4(0.0f));
  g.normal.assign(pixels, glm::vec4(0.0f));
  g.albedo.assign(pixels, glm::vec4(0.0f));
  g.depth.assign(pixels, 1.0f);
}

// ---- per tile ----

// One tile: its pixels [x0, x1] x [y0, y1] (inclusive) and, per pixel, the depth-tested fragment.
struct Tile {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float depth[kTile * kTile];
  std::int32_t fragment[kTile * kTile];  // triangle index, -1: none
  double bary[kTile * kTile][3];         // screen-space barycentrics of the fragment

  Tile(const TileGrid& grid, std::size_t tileIndex) {
    const int tx = static_cast<int>(tileIndex % grid.tilesX), ty = static_cast<int>(tileIndex / grid.tilesX);
    x0 = tx * kTile, y0 = ty * kTile;
    x1 = std::min(grid.width, x0 + kTile) - 1, y1 = std::min(grid.height, y0 + kTile) - 1;
    std::fill(std::begin(depth), std::end(depth), 1.0f);
    std::fill(std::begin(fragment), std::end(fragment), -1);
  }
  [[nodiscard]] int local(int x, int y) const { return (y - y0) * kTile + (x - x0); }
};

// The top-left rule for an edge a -> b of a triangle with positive doubled area (y down): a left
// edge runs upward, a top edge is horizontal and runs toward +x.
bool topLeft(std::int64_t dx, std::int64_t dy) { return dy < 0 || (dy == 0 && dx > 0); }

// Rasterises one triangle into the tile and depth-tests its fragments (steps 6-8).
void rasteriseTriangle(const ScreenTriangle& s, std::uint32_t t, bool snapped, Tile& tile) {
  const int ax = std::max(s.minX, tile.x0), bx = std::min(s.maxX, tile.x1);
  const int ay = std::max(s.minY, tile.y0), by = std::min(s.maxY, tile.y1);
  const bool tl0 = topLeft(s.x[2] - s.x[1], s.y[2] - s.y[1]);  // edge 1 -> 2 (opposite vertex 0)
  const bool tl1 = topLeft(s.x[0] - s.x[2], s.y[0] - s.y[2]);  // edge 2 -> 0
  const bool tl2 = topLeft(s.x[1] - s.x[0], s.y[1] - s.y[0]);  // edge 0 -> 1
  // Barycentrics for interpolation from the unsnapped positions (as lavapipe's setup does), or with
  // Options::snappedInterpolation from the snapped ones (as NVIDIA's does); coverage always uses the snapped.
  const double invArea = 1.0 / ((s.fx[1] - s.fx[0]) * (s.fy[2] - s.fy[0]) - (s.fy[1] - s.fy[0]) * (s.fx[2] - s.fx[0]));
  const double invSnapped = 1.0 / double(s.area2);  // e0 + e1 + e2 == area2 at every pixel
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
      const double l0 = snapped ? double(e0) * invSnapped : bary0(cx, cy, 1, 2) * invArea;
      const double l1 = snapped ? double(e1) * invSnapped : bary0(cx, cy, 2, 0) * invArea;
      const double l2 = 1.0 - l0 - l1;
      const float z = static_cast<float>(std::clamp(l0 * s.z[0] + l1 * s.z[1] + l2 * s.z[2], 0.0, 1.0));
      const int local = tile.local(x, y);
      if (!(z < tile.depth[local])) continue;  // VK_COMPARE_OP_LESS against the D32 value
      tile.depth[local] = z;
      tile.fragment[local] = static_cast<std::int32_t>(t);
      tile.bary[local][0] = l0, tile.bary[local][1] = l1, tile.bary[local][2] = l2;
    }
  }
}

// The box of a tile's shaded points (empty: lo > hi).
struct PointBox {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()};
  glm::dvec3 hi{-std::numeric_limits<double>::infinity()};
};

// Interpolates, textures and fills the exact values and the G-buffer of the tile's fragments
// (steps 7, 9, 10); returns the box of the points the lighting will shade.
PointBox writeGBuffer(const Tile& tile, const std::vector<ScreenTriangle>& triangles,
                      const std::vector<Material>& materials, ReferenceImage& image) {
  GBuffer& g = image.gbuffer;
  PointBox box;
  for (int y = tile.y0; y <= tile.y1; ++y) {
    for (int x = tile.x0; x <= tile.x1; ++x) {
      const int local = tile.local(x, y);
      if (tile.fragment[local] < 0) continue;
      const ScreenTriangle& s = triangles[static_cast<std::size_t>(tile.fragment[local])];
      const Material& mat = materials[s.material];
      double mu[3], sum = 0.0;
      for (int k = 0; k < 3; ++k) sum += mu[k] = tile.bary[local][k] * s.invW[k];
      Attributes a;
      for (int k = 0; k < 3; ++k) {
        const double m = mu[k] / sum;
        a.position += m * s.attributes[k].position;
        a.normal += m * s.attributes[k].normal;
        a.uv += m * s.attributes[k].uv;
      }
      const std::size_t p = static_cast<std::size_t>(y) * image.width + static_cast<std::size_t>(x);
      const glm::dvec3 N = glm::normalize(a.normal);
      const glm::dvec3 albedo = mat.texture->sample(a.uv) * mat.color;
      image.coverage[p] = 1;
      image.worldPosition[p] = a.position;
      image.normal[p] = N;
      image.albedo[p] = albedo;
      image.specular[p] = mat.specular;
      image.shininess[p] = mat.shininess;
      g.position[p] = glm::vec4(glm::vec3(a.position), 1.0f);  // RGBA32F: the nearest floats
      g.normal[p] = glm::vec4(glm::vec3(N), float(mat.shininess));
      const glm::dvec4 stored = glm::clamp(glm::dvec4(albedo, mat.specular), 0.0, 1.0);  // as gbuffer.frag clamps
      g.albedo[p] =
          glm::vec4(roundToHalf(stored.r), roundToHalf(stored.g), roundToHalf(stored.b), roundToHalf(stored.a));
      g.depth[p] = tile.depth[local];
      const glm::dvec3 x3 = image.options.fromGBuffer ? glm::dvec3(g.position[p]) : a.position;
      box.lo = glm::min(box.lo, x3);
      box.hi = glm::max(box.hi, x3);
    }
  }
  return box;
}

// The lights that can reach the box of a tile's shaded points (conservatively); every light
// without `cull`.
std::vector<std::uint32_t> tileLights(const fw::scene::Lights& lights, const PointBox& box, bool cull) {
  std::vector<std::uint32_t> lightList;
  for (std::size_t li = 0; li < lights.points.size(); ++li) {
    const fw::scene::PointLight& L = lights.points[li];
    const double r = L.radius;
    if (!cull || boxDistance2(glm::dvec3(L.position), box.lo, box.hi) <= r * r * (1.0 + kLightMargin)) {
      lightList.push_back(static_cast<std::uint32_t>(li));
    }
  }
  return lightList;
}

// Lights the tile's covered pixels from the exact values or the G-buffer's (step 11).
void shadeTile(const Tile& tile, const fw::scene::Lights& lights, const std::vector<std::uint32_t>& lightList,
               ReferenceImage& image) {
  const GBuffer& g = image.gbuffer;
  const bool fromGBuffer = image.options.fromGBuffer;
  for (int y = tile.y0; y <= tile.y1; ++y) {
    for (int x = tile.x0; x <= tile.x1; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * image.width + static_cast<std::size_t>(x);
      if (!image.coverage[p]) continue;
      glm::dvec3 xs, N, albedo;
      double ks, n;
      if (fromGBuffer) {
        xs = glm::dvec3(g.position[p]);
        N = glm::dvec3(g.normal[p]);
        albedo = glm::dvec3(g.albedo[p]);
        ks = g.albedo[p].a;
        n = g.normal[p].w;
      } else {
        xs = image.worldPosition[p];
        N = image.normal[p];
        albedo = image.albedo[p];
        ks = image.specular[p];
        n = image.shininess[p];
      }
      const glm::dvec3 V = glm::normalize(image.camera.position - xs);
      image.linear[p] = shade(lights, lightList, xs, N, V, albedo, ks, n);
    }
  }
}

}  // namespace

ReferenceImage renderReference(const fw::scene::Scene& scene, const Options& options) {
  if (options.width == 0 || options.height == 0 || options.width > 16384 || options.height > 16384) {
    throw fw::Error("cpu_shading: image size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                    " is out of range (1..16384)");
  }
  const unsigned threads = options.threads != 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  ReferenceImage image = clearedImage(scene, options);
  const DrawList list(scene);
  const std::vector<ScreenTriangle> triangles = screenTriangles(list, image.camera, threads);
  image.trianglesDrawn = triangles.size();
  const TileGrid grid = binTriangles(triangles, options.width, options.height);
  clearBuffers(image);
  parallelFor(grid.bins.size(), threads, [&](std::size_t tileIndex) {
    Tile tile(grid, tileIndex);
    for (std::uint32_t t : grid.bins[tileIndex]) rasteriseTriangle(triangles[t], t, options.snappedInterpolation, tile);
    const PointBox box = writeGBuffer(tile, triangles, list.materials, image);
    if (!options.lighting || !(box.lo.x <= box.hi.x)) return;
    shadeTile(tile, scene.lights, tileLights(scene.lights, box, options.cullLights), image);
  });
  return image;
}

}  // namespace oracle::cpu_shading
