// Forward renderer properties checked against geometry and shading computed here, independently of
// the GPU: coverage equals the analytic projected area of a cube, the background is exactly the clear
// colour, lighting follows the light, a lit pixel equals the documented formula of
// shaders/include/lighting.glsl (Blinn-Phong, then the sRGB encode) evaluated here in double
// precision, data views (normal, depth) stay linear, and every shipped scene renders cleanly.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/render/camera_control.hpp"
#include "fw/render/forward_renderer.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "vulkan_fixture.hpp"

namespace {

using namespace fw;

// A unit cube [-0.5, 0.5]^3: 24 vertices, flat outward normals, counter-clockwise seen from outside.
// Built here (not by fw::scene) so the test does not trust the code it checks.
MeshData unitCube() {
  MeshData m;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      glm::vec3 n(0.0f);
      n[axis] = static_cast<float>(sign);
      // Two tangents with u x v = n, so (0,0),(1,0),(1,1),(0,1) in (u,v) is counter-clockwise about n.
      glm::vec3 u(0.0f), v(0.0f);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) std::swap(u, v);
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      const float corners[4][2] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.5f, 0.5f}, {-0.5f, 0.5f}};
      for (const auto& c : corners) {
        m.positions.push_back(0.5f * n + c[0] * u + c[1] * v);
        m.normals.push_back(n);
        m.uvs.push_back({c[0] + 0.5f, c[1] + 0.5f});
      }
      for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    }
  }
  return m;
}

scene::Scene cubeScene(const glm::mat4& world) {
  scene::Scene s;
  scene::Model model;
  model.id = "cube";
  model.mesh = unitCube();
  s.models.push_back(model);
  scene::Instance inst;
  inst.id = "c";
  inst.model = "cube";
  inst.world = world;
  inst.color = glm::vec3(1.0f);
  inst.specular = 0.0f;
  s.techniques.push_back({"forward", {inst}});
  s.render.clearColor = glm::vec3(0.2f, 0.4f, 0.6f);  // 51, 102, 153: no rounding ties
  s.lights.ambient = glm::vec3(0.2f);
  return s;
}

class Render : public test_vulkan::ValidatedContextTest {};

struct Pixel {
  int r, g, b, a;
};
Pixel at(const render::RenderedImage& img, int x, int y) {
  const std::size_t i = (static_cast<std::size_t>(y) * img.width + static_cast<std::size_t>(x)) * 4;
  return {img.rgba[i], img.rgba[i + 1], img.rgba[i + 2], img.rgba[i + 3]};
}
int to8(double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// The sRGB transfer function as lighting.glsl documents it (IEC 61966-2-1), written out here.
double srgbEncode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
// The 8-bit value of a linear colour channel in the composite and albedo views.
int encoded8(double linear) { return to8(srgbEncode(linear)); }

// Framebuffer coordinates (pixels, y down) of a world point, with the renderer's conventions.
glm::dvec2 toPixel(const glm::dmat4& clipFromWorld, glm::dvec3 p, double w, double h) {
  const glm::dvec4 c = clipFromWorld * glm::dvec4(p, 1.0);
  return {(c.x / c.w * 0.5 + 0.5) * w, (c.y / c.w * 0.5 + 0.5) * h};
}

double cross(glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// Andrew's monotone chain.
std::vector<glm::dvec2> convexHull(std::vector<glm::dvec2> pts) {
  std::sort(pts.begin(), pts.end(), [](auto a, auto b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<glm::dvec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double polygonArea(const std::vector<glm::dvec2>& poly) {
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 p = poly[i], q = poly[(i + 1) % poly.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return std::abs(a) * 0.5;
}

// Distance from p to the polygon's boundary, negative inside (counter-clockwise hull in these coordinates).
double signedDistance(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
  double best = 1e300;
  bool inside = true;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const glm::dvec2 ab = b - a;
    const double t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
    best = std::min(best, glm::length(p - (a + t * ab)));
    if (cross(a, b, p) < 0) inside = false;
  }
  return inside ? -best : best;
}

constexpr std::uint32_t kWidth = 320, kHeight = 240;

// Faces of the transformed cube: world normal, centre, and whether the camera sees it.
struct Face {
  glm::dvec3 normal, centre;
  bool visible;
};
std::vector<Face> faces(const glm::mat4& world, glm::vec3 camera) {
  std::vector<Face> out;
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(glm::dmat4(world))));
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      glm::dvec3 n(0.0);
      n[axis] = sign;
      const glm::dvec3 c = glm::dvec3(glm::dmat4(world) * glm::dvec4(0.5 * n, 1.0));
      const glm::dvec3 wn = glm::normalize(normalMatrix * n);
      out.push_back({wn, c, glm::dot(wn, glm::dvec3(camera) - c) > 0.0});
    }
  }
  return out;
}

struct CubeSetup {
  glm::mat4 world;
  scene::Scene scene;
};

CubeSetup rotatedCube() {
  glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, -0.1f, 0.0f));
  world = glm::rotate(world, glm::radians(30.0f), glm::vec3(0, 1, 0));
  world = glm::rotate(world, glm::radians(20.0f), glm::vec3(1, 0, 0));
  world = glm::scale(world, glm::vec3(1.0f, 1.2f, 0.8f));
  CubeSetup s{world, cubeScene(world)};
  s.scene.camera.position = {2.5f, 2.0f, 4.0f};
  s.scene.camera.target = {0.0f, 0.0f, 0.0f};
  s.scene.camera.fovYDegrees = 45.0f;
  s.scene.camera.nearPlane = 0.1f;
  s.scene.camera.farPlane = 20.0f;
  scene::PointLight light;
  // The light sits 2 m in front of the first visible face, so that face faces it and the visible
  // faces next to it face away (N.L < 0).
  for (const Face& f : faces(world, s.scene.camera.position)) {
    if (f.visible) {
      light.position = glm::vec3(f.centre + 2.0 * f.normal);
      break;
    }
  }
  light.color = glm::vec3(1.0f);
  light.intensity = 8.0f;
  light.radius = 20.0f;
  s.scene.lights.points.push_back(light);
  return s;
}

TEST_F(Render, CubeCoverageEqualsProjectedHullAndBackgroundIsClearColour) {
  const CubeSetup setup = rotatedCube();
  const render::RenderedImage img =
      render::renderOffscreen(*context, setup.scene, kWidth, kHeight, render::DebugView::Composite);
  ASSERT_EQ(img.rgba.size(), std::size_t{kWidth} * kHeight * 4);

  const glm::dmat4 clipFromWorld =
      glm::dmat4(setup.scene.camera.projection(float(kWidth) / float(kHeight))) * glm::dmat4(setup.scene.camera.view());
  std::vector<glm::dvec2> corners;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 local((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    corners.push_back(
        toPixel(clipFromWorld, glm::dvec3(glm::dmat4(setup.world) * glm::dvec4(local, 1.0)), kWidth, kHeight));
  }
  const std::vector<glm::dvec2> hull = convexHull(corners);
  const double area = polygonArea(hull);
  ASSERT_GT(area, 0.05 * kWidth * kHeight) << "the cube should fill a good part of the frame";

  const Pixel clear{to8(0.2), to8(0.4), to8(0.6), 255};
  std::size_t covered = 0, backgroundChecked = 0;
  for (int y = 0; y < int(kHeight); ++y) {
    for (int x = 0; x < int(kWidth); ++x) {
      const Pixel p = at(img, x, y);
      const bool isClear = p.r == clear.r && p.g == clear.g && p.b == clear.b && p.a == clear.a;
      if (!isClear) ++covered;
      // Pixel centres clearly outside the hull (more than one pixel away) are background.
      if (signedDistance(hull, {x + 0.5, y + 0.5}) > 1.0) {
        ++backgroundChecked;
        ASSERT_TRUE(isClear) << "background pixel (" << x << ", " << y << ") is " << p.r << "," << p.g << "," << p.b
                             << "," << p.a << ", expected the clear colour " << clear.r << "," << clear.g << ","
                             << clear.b;
      }
    }
  }
  EXPECT_GT(backgroundChecked, std::size_t{kWidth} * kHeight / 3);
  EXPECT_NEAR(double(covered), area, 0.01 * area) << "covered pixels vs analytic projected area";
}

// Covered pixels of a cube rendered with world matrix `world` by the GpuScene path, judged against
// the analytic hull of its projected corners (computed here).
struct HullCheck {
  std::size_t covered = 0, wrongOutside = 0;
  double area = 0.0;
};
HullCheck checkAgainstHull(const std::vector<std::uint8_t>& rgba, const scene::Camera& camera, const glm::mat4& world) {
  const glm::dmat4 clipFromWorld =
      glm::dmat4(camera.projection(float(kWidth) / float(kHeight))) * glm::dmat4(camera.view());
  std::vector<glm::dvec2> corners;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 local((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    corners.push_back(toPixel(clipFromWorld, glm::dvec3(glm::dmat4(world) * glm::dvec4(local, 1.0)), kWidth, kHeight));
  }
  const std::vector<glm::dvec2> hull = convexHull(corners);
  HullCheck out;
  out.area = polygonArea(hull);
  const int clear[4] = {to8(0.2), to8(0.4), to8(0.6), 255};
  for (int y = 0; y < int(kHeight); ++y) {
    for (int x = 0; x < int(kWidth); ++x) {
      const std::size_t i = (std::size_t(y) * kWidth + std::size_t(x)) * 4;
      const bool isClear =
          rgba[i] == clear[0] && rgba[i + 1] == clear[1] && rgba[i + 2] == clear[2] && rgba[i + 3] == clear[3];
      if (!isClear) ++out.covered;
      if (!isClear && signedDistance(hull, {x + 0.5, y + 0.5}) > 1.0) ++out.wrongOutside;
    }
  }
  return out;
}

// A sample moves an instance with GpuScene::setWorld between frames, without rebuilding anything:
// the next frame covers exactly the new projected hull (out of view: nothing at all).
TEST_F(Render, SetWorldMovesTheInstanceInTheNextFrame) {
  const CubeSetup setup = rotatedCube();
  core::OffscreenTarget target(*context, VkExtent2D{kWidth, kHeight}, 1);
  render::GpuScene gpuScene(*context, setup.scene);
  ASSERT_EQ(gpuScene.instanceCount(), 1u);
  EXPECT_EQ(gpuScene.instanceIndex("c"), 0u);
  EXPECT_THROW((void)gpuScene.instanceIndex("no-such-instance"), fw::Error);
  const std::unique_ptr<render::Renderer> renderer = render::makeRenderer("forward", *context, gpuScene, target, {1});
  auto frame = [&] {
    renderer->update(0, setup.scene.camera);
    context->submitImmediate([&](VkCommandBuffer cmd) { renderer->record(cmd, 0, 0); });
    return target.readback(0);
  };
  const glm::mat4 moved = glm::translate(glm::mat4(1.0f), glm::vec3(-0.6f, 0.4f, -0.5f)) * setup.world;
  const glm::mat4 away =
      glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 100.0f)) * setup.world;  // behind the camera
  for (const glm::mat4& world : {setup.world, moved, away}) {
    gpuScene.setWorld(0, world);
    const HullCheck check = checkAgainstHull(frame(), setup.scene.camera, world);
    EXPECT_EQ(check.wrongOutside, 0u) << "covered pixels more than a pixel outside the moved cube's hull";
    if (world == away) {
      EXPECT_EQ(check.covered, 0u) << "a cube behind the camera covers nothing";
    } else {
      ASSERT_GT(check.area, 1000.0);
      EXPECT_NEAR(double(check.covered), check.area, 0.01 * check.area) << "covered pixels vs the moved hull's area";
    }
  }
  EXPECT_THROW(gpuScene.setWorld(1, setup.world), fw::Error);
}

TEST_F(Render, MissingTextureFileErrorNamesTheFile) {
  scene::Scene s = cubeScene(glm::mat4(1.0f));
  s.textures.push_back({"missing", "no/such/texture.png", true});
  try {
    const render::GpuScene gpuScene(*context, s);
    FAIL() << "expected fw::Error";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/texture.png"), std::string::npos) << e.what();
  }
}

TEST_F(Render, MirroredFlagFollowsTheDeterminant) {
  const CubeSetup setup = rotatedCube();
  render::GpuScene gpuScene(*context, setup.scene);
  EXPECT_FALSE(gpuScene.instances()[0].mirrored);
  gpuScene.setWorld(0, glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f)));
  EXPECT_TRUE(gpuScene.instances()[0].mirrored);
  gpuScene.setWorld(0, glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, -1.0f, 1.0f)));  // a half turn, not a mirror
  EXPECT_FALSE(gpuScene.instances()[0].mirrored);
}

TEST_F(Render, FactoryBuildsEveryModeAndNamesThemForAnUnknownOne) {
  const CubeSetup setup = rotatedCube();
  core::OffscreenTarget target(*context, VkExtent2D{16, 16}, 1);
  const render::GpuScene gpuScene(*context, setup.scene);
  EXPECT_EQ(render::builtRenderModes(), render::renderModeNames()) << "every mode of docs/render-modes.md is built";
  for (const std::string& mode : render::renderModeNames()) {
    EXPECT_EQ(render::makeRenderer(mode, *context, gpuScene, target)->mode(), mode);
  }
  try {
    (void)render::makeRenderer("defered", *context, gpuScene, target);
    ADD_FAILURE() << "an unknown mode must throw";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("deferred-tiled"), std::string::npos) << "should list the modes: " << e.what();
  }
  scene::Scene misnamed = setup.scene;
  misnamed.render.mode = "deferred-tiles";
  EXPECT_THROW((void)render::renderOffscreen(*context, misnamed, 16, 16, render::DebugView::Composite), fw::Error)
      << "renderOffscreen follows the scene's mode";
  EXPECT_NO_THROW((void)render::renderOffscreen(*context, misnamed, 16, 16, render::DebugView::Composite, "forward"));
}

TEST_F(Render, FaceTowardTheLightIsBrighterThanFaceAwayFromIt) {
  const CubeSetup setup = rotatedCube();
  const render::RenderedImage img =
      render::renderOffscreen(*context, setup.scene, kWidth, kHeight, render::DebugView::Composite);
  const glm::dmat4 clipFromWorld =
      glm::dmat4(setup.scene.camera.projection(float(kWidth) / float(kHeight))) * glm::dmat4(setup.scene.camera.view());
  const glm::dvec3 light(setup.scene.lights.points[0].position);
  const Face* toward = nullptr;
  const Face* away = nullptr;
  double best = -2, worst = 2;
  const std::vector<Face> all = faces(setup.world, setup.scene.camera.position);
  for (const Face& f : all) {
    if (!f.visible) continue;
    const double nl = glm::dot(f.normal, glm::normalize(light - f.centre));
    if (nl > best) best = nl, toward = &f;
    if (nl < worst) worst = nl, away = &f;
  }
  ASSERT_TRUE(toward && away && toward != away);
  ASSERT_GT(best, 0.3) << "set-up: a visible face should face the light";
  ASSERT_LT(worst, 0.0) << "set-up: a visible face should face away from the light";

  auto brightness = [&](const Face& f) {
    const glm::dvec2 p = toPixel(clipFromWorld, f.centre, kWidth, kHeight);
    double sum = 0;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Pixel q = at(img, int(p.x) + dx, int(p.y) + dy);
        sum += q.r + q.g + q.b;
      }
    }
    return sum / 27.0;
  };
  const double lit = brightness(*toward), unlit = brightness(*away);
  EXPECT_GT(lit, unlit + 10.0);
  // A face with N.L < 0 receives only the ambient term: ambient * albedo = 0.2, sRGB-encoded
  // (0.4845 -> 124), within one step.
  EXPECT_NEAR(unlit, encoded8(0.2), 1.0);
}

TEST_F(Render, NormalViewOfAxisAlignedFacesIsTheNormalColour) {
  scene::Scene s = cubeScene(glm::mat4(1.0f));
  s.camera.position = {2.0f, 2.5f, 3.0f};  // sees +X, +Y, +Z
  s.camera.target = {0.0f, 0.0f, 0.0f};
  const render::RenderedImage img = render::renderOffscreen(*context, s, kWidth, kHeight, render::DebugView::Normal);
  const glm::dmat4 clipFromWorld =
      glm::dmat4(s.camera.projection(float(kWidth) / float(kHeight))) * glm::dmat4(s.camera.view());
  for (int axis = 0; axis < 3; ++axis) {
    glm::dvec3 n(0.0);
    n[axis] = 1.0;
    const glm::dvec2 p = toPixel(clipFromWorld, 0.5 * n, kWidth, kHeight);
    const Pixel q = at(img, int(p.x), int(p.y));
    const int got[3] = {q.r, q.g, q.b};
    for (int c = 0; c < 3; ++c) {
      // N*0.5+0.5: 1.0 -> 255; 0.5 -> 127.5, which an implementation may round either way.
      if (c == axis) {
        EXPECT_EQ(got[c], 255) << "face +"
                               << "XYZ"[axis] << " channel " << c;
      } else {
        EXPECT_TRUE(got[c] == 127 || got[c] == 128) << "face +"
                                                    << "XYZ"[axis] << " channel " << c << " = " << got[c];
      }
    }
    EXPECT_EQ(q.a, 255);
  }
}

TEST_F(Render, DepthViewIsLinearViewDepth) {
  scene::Scene s = cubeScene(glm::mat4(1.0f));
  s.camera.position = {0.0f, 0.0f, 3.0f};  // looks straight at the +Z face, at view depth 2.5
  s.camera.target = {0.0f, 0.0f, 0.0f};
  s.camera.nearPlane = 0.5f;
  s.camera.farPlane = 8.5f;
  const render::RenderedImage img = render::renderOffscreen(*context, s, kWidth, kHeight, render::DebugView::Depth);
  const Pixel q = at(img, kWidth / 2, kHeight / 2);
  const int expected = to8((2.5 - 0.5) / (8.5 - 0.5));  // 0.25 -> 63.75 -> 64
  EXPECT_NEAR(q.r, expected, 1);
  EXPECT_EQ(q.r, q.g);
  EXPECT_EQ(q.g, q.b);
}

// A cube seen straight on its +Z face from (0, 0, 3): with an odd image size the centre pixel's
// centre is the image centre, whose ray hits the face exactly at (0, 0, 0.5).
scene::Scene frontFaceScene() {
  scene::Scene s = cubeScene(glm::mat4(1.0f));
  s.camera.position = {0.0f, 0.0f, 3.0f};
  s.camera.target = {0.0f, 0.0f, 0.0f};
  s.camera.fovYDegrees = 40.0f;
  return s;
}
constexpr std::uint32_t kOddWidth = 161, kOddHeight = 121;

TEST_F(Render, AlbedoViewIsTheSrgbEncodedInstanceColour) {
  // Values on both pieces of the transfer function: the linear toe (c <= 0.0031308) and the power
  // curve; a plain gamma 2.2 would miss the toe values by several steps.
  const double values[] = {0.0, 0.001, 0.0031308, 0.01, 0.05, 0.2, 0.5, 0.8, 1.0};
  for (std::size_t first = 0; first < std::size(values); first += 3) {
    scene::Scene s = frontFaceScene();
    const glm::dvec3 c(values[first], values[first + 1], values[first + 2]);
    s.techniques[0].instances[0].color = glm::vec3(c);  // untextured: the white fallback texture
    const render::RenderedImage img =
        render::renderOffscreen(*context, s, kOddWidth, kOddHeight, render::DebugView::Albedo);
    const Pixel q = at(img, kOddWidth / 2, kOddHeight / 2);
    const int got[3] = {q.r, q.g, q.b};
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(got[ch], encoded8(c[ch]), 1) << "linear albedo " << c[ch] << " (expected round(255 * srgbEncode))";
    }
    EXPECT_EQ(q.a, 255);
  }
}

TEST_F(Render, CompositePixelEqualsTheDocumentedFormula) {
  scene::Scene s = frontFaceScene();
  scene::Instance& inst = s.techniques[0].instances[0];
  inst.color = {0.7f, 0.5f, 0.3f};
  inst.specular = 0.5f;
  inst.shininess = 16.0f;
  s.lights.ambient = {0.05f, 0.06f, 0.07f};
  scene::PointLight front;  // in front of the face, off axis: diffuse and specular both matter
  front.position = {0.3f, 0.4f, 2.0f};
  front.color = {1.0f, 0.8f, 0.6f};
  front.intensity = 1.5f;
  front.radius = 4.0f;
  scene::PointLight outOfRange = front;  // beyond its radius: the window makes it exactly 0
  outOfRange.position = {0.0f, 0.0f, 4.0f};
  outOfRange.radius = 3.0f;
  s.lights.points = {front, outOfRange};

  // lighting.glsl's formula, in double precision, at x = (0, 0, 0.5), N = V = +Z.
  const glm::dvec3 x(0.0, 0.0, 0.5), N(0.0, 0.0, 1.0);
  const glm::dvec3 V = glm::normalize(glm::dvec3(s.camera.position) - x);
  const glm::dvec3 albedo(inst.color);
  glm::dvec3 colour = glm::dvec3(s.lights.ambient) * albedo;
  for (const scene::PointLight& L : s.lights.points) {
    const glm::dvec3 toLight = glm::dvec3(L.position) - x;
    const double d = glm::length(toLight);
    const glm::dvec3 Ldir = toLight / d;
    const double q = d / double(L.radius);
    const double window = std::pow(std::clamp(1.0 - q * q * q * q, 0.0, 1.0), 2.0);
    const double attenuation = double(L.intensity) * window / (1.0 + d * d);
    const double cosine = std::max(glm::dot(N, Ldir), 0.0);
    const glm::dvec3 diffuse = albedo * cosine;
    double specular = 0.0;
    if (cosine > 0.0) {
      const glm::dvec3 H = glm::normalize(Ldir + V);
      specular = double(inst.specular) * std::pow(std::max(glm::dot(N, H), 0.0), double(inst.shininess)) * cosine;
    }
    colour += glm::dvec3(L.color) * attenuation * (diffuse + glm::dvec3(specular));
  }
  ASSERT_LT(std::max({colour.r, colour.g, colour.b}), 0.95) << "set-up: keep the pixel away from clipping";
  ASSERT_GT(std::min({colour.r, colour.g, colour.b}), 0.1) << "set-up: the light should matter";

  const render::RenderedImage img =
      render::renderOffscreen(*context, s, kOddWidth, kOddHeight, render::DebugView::Composite);
  const Pixel p = at(img, kOddWidth / 2, kOddHeight / 2);
  const int got[3] = {p.r, p.g, p.b};
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_NEAR(got[ch], encoded8(colour[ch]), 1)
        << "channel " << ch << ": linear " << colour[ch] << ", without the sRGB encode it would be " << to8(colour[ch]);
  }
}

// A window surface may offer only an *_SRGB format, which encodes on store: the renderer must then
// leave the encode to the hardware (and pre-decode data views and the clear colour), so the stored
// bytes equal those of the UNORM target, the reference of every other test here.
TEST_F(Render, SrgbTargetStoresTheSameBytesAsUnormTarget) {
  const CubeSetup setup = rotatedCube();
  for (render::DebugView view : {render::DebugView::Composite, render::DebugView::Normal}) {
    std::vector<std::uint8_t> bytes[2];
    const VkFormat formats[2] = {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8B8A8_SRGB};
    for (int i = 0; i < 2; ++i) {
      core::OffscreenTarget target(*context, VkExtent2D{kWidth, kHeight}, 1, formats[i]);
      const render::GpuScene gpuScene(*context, setup.scene);
      render::ForwardRenderer renderer(*context, gpuScene, target, 1, view);
      renderer.update(0, setup.scene.camera);
      context->submitImmediate([&](VkCommandBuffer cmd) { renderer.record(cmd, 0, 0); });
      bytes[i] = target.readback(0);
    }
    ASSERT_EQ(bytes[0].size(), bytes[1].size());
    int largest = 0;
    for (std::size_t i = 0; i < bytes[0].size(); ++i) largest = std::max(largest, std::abs(bytes[0][i] - bytes[1][i]));
    EXPECT_LE(largest, 1) << "view " << render::debugViewName(view) << ": largest difference in 8-bit steps";
  }
}

// A clear colour on a rounding tie (0.1 * 255 = 25.5) must not be handed to the device as such:
// conforming devices round a tie either way (lavapipe 26, NVIDIA 25 were seen), so the value
// given is the byte the contract names, round(255 c), as k / 255, which every device stores as k.
TEST_F(Render, ClearValueIsTheContractsByteWhateverTheDevicesTieRule) {
  scene::Scene s = rotatedCube().scene;
  s.render.clearColor = glm::vec3(0.1f, 0.5f, 0.3f);  // 25.5, 127.5, 76.5: every channel a tie
  core::OffscreenTarget target(*context, VkExtent2D{4, 4}, 1);
  const glm::vec4 clear = render::storedClearColor(s, target);
  for (int i = 0; i < 3; ++i) {
    const double scaled = static_cast<double>(clear[i]) * 255.0;
    EXPECT_NEAR(scaled, static_cast<double>(to8(s.render.clearColor[i])), 1e-4) << "channel " << i;
  }
}

// ---- the interactive cameras (plain math, hand-computed expectations) ----

void expectNear(glm::vec3 got, glm::vec3 want, const char* what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-5f) << what << " component " << i;
}

TEST(OrbitCamera, PositionFollowsYawAndPitchAroundTheTarget) {
  render::OrbitCamera o;
  o.target = {1.0f, 2.0f, 3.0f};
  o.radius = 2.0f;
  expectNear(o.position(), {1.0f, 2.0f, 5.0f}, "yaw 0: on +Z of the target");
  o.yawDegrees = 90.0f;
  expectNear(o.position(), {3.0f, 2.0f, 3.0f}, "yaw 90: on +X");
  o.yawDegrees = 180.0f;
  expectNear(o.position(), {1.0f, 2.0f, 1.0f}, "yaw 180: on -Z");
  o.yawDegrees = 0.0f;
  o.pitchDegrees = 30.0f;  // height r sin 30 = 1, horizontal r cos 30 = sqrt(3)
  expectNear(o.position(), {1.0f, 3.0f, 3.0f + std::sqrt(3.0f)}, "pitch 30");
}

TEST(OrbitCamera, AroundInvertsPositionAndRotateClampsThePitch) {
  scene::Camera c;
  c.target = {1.0f, 0.0f, -2.0f};
  c.position = {1.0f + 3.0f, 0.0f, -2.0f};  // 3 m on +X: yaw 90, pitch 0
  render::OrbitCamera o = render::OrbitCamera::around(c);
  EXPECT_NEAR(o.radius, 3.0f, 1e-5f);
  EXPECT_NEAR(o.yawDegrees, 90.0f, 1e-4f);
  EXPECT_NEAR(o.pitchDegrees, 0.0f, 1e-4f);
  expectNear(o.position(), c.position, "around() then position()");
  o.rotate(10.0f, 200.0f);
  EXPECT_NEAR(o.yawDegrees, 100.0f, 1e-4f);
  EXPECT_EQ(o.pitchDegrees, render::OrbitCamera::kMaxPitch);
  o.rotate(0.0f, -500.0f);
  EXPECT_EQ(o.pitchDegrees, -render::OrbitCamera::kMaxPitch);
  o.minRadius = 1.0f;
  o.maxRadius = 4.0f;
  o.zoom(0.1f);
  EXPECT_EQ(o.radius, 1.0f);
  o.zoom(100.0f);
  EXPECT_EQ(o.radius, 4.0f);
  o.zoom(0.5f);
  EXPECT_EQ(o.radius, 2.0f);
  // The camera it gives looks at the target from position(), up +Y, the base's lens kept.
  c.fovYDegrees = 33.0f;
  const scene::Camera out = o.camera(c);
  expectNear(out.position, o.position(), "camera position");
  expectNear(out.target, c.target, "camera target");
  EXPECT_EQ(out.fovYDegrees, 33.0f);
  expectNear(out.up, {0.0f, 1.0f, 0.0f}, "up");
}

TEST(FlyCamera, ForwardRightAndMoveFollowTheHeading) {
  render::FlyCamera f;
  expectNear(f.forward(), {0.0f, 0.0f, -1.0f}, "yaw 0 looks along -Z");
  expectNear(f.right(), {1.0f, 0.0f, 0.0f}, "yaw 0: right is +X");
  f.yawDegrees = 90.0f;  // turned left
  expectNear(f.forward(), {-1.0f, 0.0f, 0.0f}, "yaw 90 looks along -X");
  expectNear(f.right(), {0.0f, 0.0f, -1.0f}, "yaw 90: right is -Z");
  f.move(2.0f, 1.0f, 0.5f);
  expectNear(f.position, {-2.0f, 0.5f, -1.0f}, "2 ahead, 1 right, 0.5 up");
  f.yawDegrees = 0.0f;
  f.pitchDegrees = 45.0f;
  const float h = std::sqrt(0.5f);
  expectNear(f.forward(), {0.0f, h, -h}, "pitch 45 looks up at 45 degrees");
  expectNear(f.right(), {1.0f, 0.0f, 0.0f}, "right stays horizontal");
  f.turn(0.0f, 90.0f);
  EXPECT_EQ(f.pitchDegrees, render::FlyCamera::kMaxPitch);
}

TEST(FlyCamera, FromLooksAtTheTargetAndTheViewPutsItAhead) {
  scene::Camera c;
  c.position = {0.0f, 1.0f, 0.0f};
  c.target = {-3.0f, 1.0f, 0.0f};  // along -X: yaw 90
  const render::FlyCamera f = render::FlyCamera::from(c);
  EXPECT_NEAR(f.yawDegrees, 90.0f, 1e-4f);
  EXPECT_NEAR(f.pitchDegrees, 0.0f, 1e-4f);
  // A point 5 m ahead is on the view axis, 5 m in front (-Z in view space, right-handed).
  const glm::vec4 ahead = f.camera(c).view() * glm::vec4(f.position + 5.0f * f.forward(), 1.0f);
  expectNear(glm::vec3(ahead), {0.0f, 0.0f, -5.0f}, "view space of a point ahead");
  // A point 1 m to the right lands on +X in view space.
  const glm::vec4 right = f.camera(c).view() * glm::vec4(f.position + f.forward() * 5.0f + f.right(), 1.0f);
  expectNear(glm::vec3(right), {1.0f, 0.0f, -5.0f}, "view space of a point to the right");
}

// ---- every shipped scene (scenes/*.json) ----

std::vector<std::string> shippedSceneNames() {
  std::vector<std::string> names;
  const std::filesystem::path dir = std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes";
  if (std::filesystem::is_directory(dir)) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedSceneRender : public Render, public ::testing::WithParamInterface<std::string> {};

// Every shipped scene renders with zero validation messages (TearDown), frames its objects (the
// covered pixels, those not of the clear colour, are a sensible share of the picture: neither a speck
// nor a wall) and is well exposed: the median brightest channel of covered pixels is a mid-tone
// (the scenes before the sRGB encode had medians of 9-15 out of 255) and few pixels clip at 255.
TEST_P(ShippedSceneRender, RendersCleanlyFramedAndWellExposed) {
  const std::filesystem::path file = std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes" / (GetParam() + ".json");
  const scene::Scene s = scene::loadScene(file);
  constexpr int w = 320, h = 240;
  const render::RenderedImage img = render::renderOffscreen(*context, s, w, h, render::DebugView::Composite);
  const Pixel clear{to8(s.render.clearColor.r), to8(s.render.clearColor.g), to8(s.render.clearColor.b), 255};
  std::vector<int> brightest;  // max(r, g, b) of each covered pixel
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Pixel p = at(img, x, y);
      if (p.r == clear.r && p.g == clear.g && p.b == clear.b) continue;
      brightest.push_back(std::max({p.r, p.g, p.b}));
    }
  }
  const double share = double(brightest.size()) / double(w * h);
  EXPECT_GE(share, 0.05) << file << ": the objects cover only " << 100 * share << "% of the picture";
  EXPECT_LE(share, 0.95) << file << ": the objects cover " << 100 * share << "% of the picture";
  if (brightest.empty()) return;
  std::sort(brightest.begin(), brightest.end());
  const int median = brightest[brightest.size() / 2];
  const auto clipped = static_cast<std::size_t>(std::count(brightest.begin(), brightest.end(), 255));
  EXPECT_GE(median, 64) << file << ": under-exposed (median brightest channel " << median << " of 255)";
  EXPECT_LE(median, 224) << file << ": over-exposed (median brightest channel " << median << " of 255)";
  EXPECT_LT(double(clipped), 0.1 * double(brightest.size()))
      << file << ": " << clipped << " of " << brightest.size() << " covered pixels clip at 255";
}

INSTANTIATE_TEST_SUITE_P(SceneFiles, ShippedSceneRender, ::testing::ValuesIn(shippedSceneNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ShippedSceneRender);

}  // namespace
