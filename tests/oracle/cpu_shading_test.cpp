// Properties of the CPU shading reference (oracle/cpu_shading), each against an expectation built by
// hand here: where a pinhole camera maps a point (and the same for the library's Camera matrices, so
// an inverted aspect ratio there fails), which pixel centres the top-left rule covers, what a linear
// repeat sampler returns between texels, how half floats round, that a mirrored instance shows its
// outside, that light is additive, and that the per-tile light culling changes no bit.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "fw/scene/png.hpp"
#include "image_check.hpp"
#include "oracle/cpu_shading/reference.hpp"
#include "test_scenes.hpp"

namespace {

namespace cs = oracle::cpu_shading;
using test_scenes::camera;

constexpr double kPi = 3.14159265358979323846;

// A pinhole camera by definition: a point eye + d f + X s + Y u (f forward, s right, u up, unit and
// orthogonal) is seen at tan-angles X/d, Y/d; the frustum's top edge is Y/d = tan(fovY/2), its right
// edge X/d = aspect tan(fovY/2). Framebuffer: x right from the left edge, y down from the top edge.
struct Pinhole {
  glm::dvec3 eye, f, s, u;
  double t, aspect, width, height, nearPlane, farPlane;
  Pinhole(const fw::scene::Camera& c, double w, double h)
      : eye(c.position), width(w), height(h), nearPlane(c.nearPlane), farPlane(c.farPlane) {
    f = glm::normalize(glm::dvec3(c.target) - eye);
    s = glm::normalize(glm::cross(f, glm::dvec3(c.up)));
    u = glm::cross(s, f);
    t = std::tan(double(c.fovYDegrees) * kPi / 360.0);
    aspect = w / h;
  }
  // The world point at framebuffer (x, y) and distance d along f.
  [[nodiscard]] glm::dvec3 point(double x, double y, double d) const {
    const double X = (2.0 * x / width - 1.0) * aspect * t * d;
    const double Y = (1.0 - 2.0 * y / height) * t * d;
    return eye + d * f + X * s + Y * u;
  }
  // Vulkan depth of a point at distance d: 0 at near, 1 at far, F (d - n) / (d (F - n)).
  [[nodiscard]] double depth(double d) const { return farPlane * (d - nearPlane) / (d * (farPlane - nearPlane)); }
};

struct Probe {
  double x, y, d;
};
const Probe kProbes[] = {
    {100.0, 0.0, 1.0},    // the top edge of the frustum, in the middle: row 0.0
    {100.0, 100.0, 3.0},  // the bottom edge
    {200.0, 50.0, 2.0},   // the right edge: needs the aspect ratio
    {0.0, 50.0, 7.5},     // the left edge
    {200.0, 0.0, 4.0},    // the top-right corner
    {37.25, 81.5, 0.1},   // on the near plane: depth 0
    {150.0, 20.0, 40.0},  // on the far plane: depth 1
    {12.0, 66.0, 5.0},
};

const fw::scene::Camera kCameras[] = {
    camera({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, 60.0f, 0.1f, 40.0f),
    camera({1.0f, 2.0f, 3.0f}, {-2.0f, 0.5f, -4.0f}, 35.0f, 0.1f, 40.0f),
};

TEST(Projection, ReferenceMapsFrustumEdgesToImageEdgesAtAspectTwo) {
  for (const fw::scene::Camera& c : kCameras) {
    const Pinhole pin(c, 200.0, 100.0);  // aspect 2
    const cs::ReferenceCamera frame = cs::ReferenceCamera::make(c, 200, 100);
    for (const Probe& p : kProbes) {
      const glm::dvec3 got = frame.framebufferPosition(pin.point(p.x, p.y, p.d));
      EXPECT_NEAR(got.x, p.x, 1e-9) << "probe (" << p.x << ", " << p.y << ", d " << p.d << ")";
      EXPECT_NEAR(got.y, p.y, 1e-9) << "probe (" << p.x << ", " << p.y << ", d " << p.d << ")";
      EXPECT_NEAR(got.z, pin.depth(p.d), 1e-12) << "probe (" << p.x << ", " << p.y << ", d " << p.d << ")";
    }
  }
}

// The library's Camera::view()/projection() (float) against the same pinhole: the GPU renders with
// them, so a wrong aspect or a flipped axis there is caught here, independent of the reference.
TEST(Projection, LibraryCameraMapsFrustumEdgesToImageEdgesAtAspectTwo) {
  for (const fw::scene::Camera& c : kCameras) {
    const Pinhole pin(c, 200.0, 100.0);
    const glm::dmat4 clipFromWorld = glm::dmat4(c.projection(2.0f)) * glm::dmat4(c.view());
    for (const Probe& p : kProbes) {
      const glm::dvec4 clip = clipFromWorld * glm::dvec4(pin.point(p.x, p.y, p.d), 1.0);
      const double x = (clip.x / clip.w + 1.0) * 100.0, y = (clip.y / clip.w + 1.0) * 50.0, z = clip.z / clip.w;
      EXPECT_NEAR(x, p.x, 2e-3) << "probe (" << p.x << ", " << p.y << ", d " << p.d << ")";
      EXPECT_NEAR(y, p.y, 2e-3) << "probe (" << p.x << ", " << p.y << ", d " << p.d << ")";
      EXPECT_NEAR(z, pin.depth(p.d), 1e-4) << "probe (" << p.x << ", " << p.y << ", d " << p.d << ")";
    }
  }
}

// A camera at the origin looking down -Z at a quad parallel to the image plane whose corners land on
// the framebuffer points given (x0, y0)-(x1, y1), at distance 1.
fw::scene::Scene screenQuad(double x0, double y0, double x1, double y1, double width, double height) {
  fw::scene::Scene s = test_scenes::scene({}, {});
  s.camera = camera({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, 90.0f, 0.1f, 10.0f);
  const Pinhole pin(s.camera, width, height);
  const glm::dvec3 a = pin.point(x0, y1, 1.0), b = pin.point(x1, y0, 1.0);  // bottom-left, top-right
  fw::scene::Model m;
  m.id = "quad";
  m.mesh = test_scenes::quad(glm::vec3(a), glm::vec3(b.x - a.x, 0.0, 0.0), glm::vec3(0.0, b.y - a.y, 0.0));
  s.models.push_back(m);
  s.techniques[0].instances.push_back(test_scenes::instance("quad"));
  return s;
}

// Edges through pixel centres: the left (x = 10.5) and top (y = 5.5) edges include their centres,
// the right (x = 20.5) and bottom (y = 15.5) edges do not, and the shared diagonal (through centres
// too) covers each of its pixels once: exactly columns 10..19 by rows 5..14.
TEST(Rasterisation, TopLeftRuleOnEdgesThroughPixelCentres) {
  const fw::scene::Scene s = screenQuad(10.5, 5.5, 20.5, 15.5, 40, 20);
  const cs::ReferenceImage frame = cs::renderReference(s, {.width = 40, .height = 20, .lighting = false});
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 40; ++x) {
      const bool expected = x >= 10 && x <= 19 && y >= 5 && y <= 14;
      EXPECT_EQ(frame.coverage[std::size_t(y) * 40 + x] != 0, expected) << "pixel (" << x << ", " << y << ")";
    }
  }
}

// A quad from the frustum's top edge (row 0.0) down to y = 10 covers rows 0..9, whole width.
TEST(Rasterisation, QuadFromTheFrustumTopEdgeCoversRowsFromZero) {
  const fw::scene::Scene s = screenQuad(0.0, 0.0, 30.0, 10.0, 30, 24);
  const cs::ReferenceImage frame = cs::renderReference(s, {.width = 30, .height = 24, .lighting = false});
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 30; ++x) {
      EXPECT_EQ(frame.coverage[std::size_t(y) * 30 + x] != 0, y < 10) << "pixel (" << x << ", " << y << ")";
    }
  }
}

// Interpolation (step 7): a quad parallel to the image plane, its corners off the 1/256 grid. From the
// unsnapped positions every covered pixel centre shows the world point the pinhole sees there; with
// Options::snappedInterpolation it shows the point of the snapped rectangle's affine map (corner X
// snapped to round(256 X) / 256), as a GPU that interpolates from its snapped positions does.
TEST(Rasterisation, AttributesFollowTheUnsnappedOrTheSnappedPositions) {
  const double x0 = 10.3017, y0 = 5.1234, x1 = 30.7771, y1 = 17.913;  // 256 x: fractions far from 0.5
  const fw::scene::Scene s = screenQuad(x0, y0, x1, y1, 40, 24);
  const Pinhole pin(s.camera, 40, 24);
  auto snap = [](double v) { return std::round(v * 256.0) / 256.0; };
  const double sx0 = snap(x0), sy0 = snap(y0), sx1 = snap(x1), sy1 = snap(y1);
  for (const bool snapped : {false, true}) {
    const cs::ReferenceImage frame =
        cs::renderReference(s, {.width = 40, .height = 24, .lighting = false, .snappedInterpolation = snapped});
    int covered = 0;
    double largestShift = 0.0;  // between the two expectations, so that they can be told apart
    for (int y = 0; y < 24; ++y) {
      for (int x = 0; x < 40; ++x) {
        const std::size_t p = std::size_t(y) * 40 + x;
        if (!frame.coverage[p]) continue;
        ++covered;
        const double cx = x + 0.5, cy = y + 0.5;
        const glm::dvec3 unsnappedPoint = pin.point(cx, cy, 1.0);
        const glm::dvec3 snappedPoint =
            pin.point(x0 + (cx - sx0) / (sx1 - sx0) * (x1 - x0), y0 + (cy - sy0) / (sy1 - sy0) * (y1 - y0), 1.0);
        largestShift = std::max(largestShift, glm::length(snappedPoint - unsnappedPoint));
        const glm::dvec3 expected = snapped ? snappedPoint : unsnappedPoint;
        ASSERT_LT(glm::length(frame.worldPosition[p] - expected), 1e-6)  // the corners are floats
            << "pixel (" << x << ", " << y << "), snapped " << snapped;
      }
    }
    EXPECT_EQ(covered, 21 * 13);    // columns 10..30, rows 5..17 by the centres
    EXPECT_GT(largestShift, 1e-4);  // a 1/512-pixel shift is 2e-4 here
  }
}

// A 2x2 texture stretched over a 4x4 image: pixel centres sit at texel coordinates -0.25, 0.25, 0.75,
// 1.25, so the linear filter blends texels 0 and 1 with weights (0.75, 0.25) in columns 0, 1 and
// (0.25, 0.75) in columns 2, 3 (column 0 wraps to texel 1 by repeat addressing), the same for rows.
// An sRGB ("C") texture is decoded before blending, a data ("D") texture is not.
TEST(Texture, LinearFilterRepeatAndSrgbDecodeBeforeBlending) {
  const std::uint8_t texels[2][2][3] = {{{200, 40, 10}, {30, 180, 90}},
                                        {{120, 60, 250}, {10, 220, 140}}};  // [row][col]
  std::vector<std::uint8_t> rgba(16, 255);
  for (int i = 0; i < 4; ++i) {
    for (int ch = 0; ch < 3; ++ch) rgba[4 * i + ch] = texels[i / 2][i % 2][ch];
  }
  const std::filesystem::path png = std::filesystem::temp_directory_path() / "cpu_shading_test_2x2.png";
  fw::scene::writePng(png, 2, 2, rgba);
  const double w1[4] = {0.25, 0.25, 0.75, 0.75};  // weight of texel 1 per column (and row)

  for (const bool srgb : {true, false}) {
    fw::scene::Scene s = test_scenes::scene({}, {});
    s.camera = camera({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, 90.0f, 0.1f, 10.0f);
    // The quad z = -1, x, y in [-1, 1] fills the view exactly; uv (0, 0) at the top-left corner.
    fw::scene::Model m;
    m.id = "quad";
    m.mesh.positions = {{-1, 1, -1}, {1, 1, -1}, {1, -1, -1}, {-1, -1, -1}};
    m.mesh.normals.assign(4, glm::vec3(0, 0, 1));
    m.mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.mesh.indices = {0, 2, 1, 0, 3, 2};  // counter-clockwise seen from +Z
    s.models.push_back(m);
    s.textures.push_back({"tex", png, srgb});
    fw::scene::Instance inst = test_scenes::instance("quad");
    inst.textures = {"tex"};
    s.techniques[0].instances.push_back(inst);
    const cs::ReferenceImage frame = cs::renderReference(s, {.width = 4, .height = 4, .lighting = false});
    const fw::scene::Image8 img = cs::viewImage(frame, cs::View::Albedo);
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 4; ++x) {
        for (int ch = 0; ch < 3; ++ch) {
          auto lin = [&](int row, int col) {
            const double v = texels[row][col][ch] / 255.0;
            return srgb ? (v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4)) : v;
          };
          const double a = w1[x], b = w1[y];
          const double expected =
              (1 - a) * (1 - b) * lin(0, 0) + a * (1 - b) * lin(0, 1) + (1 - a) * b * lin(1, 0) + a * b * lin(1, 1);
          const double encoded = expected <= 0.0031308 ? 12.92 * expected : 1.055 * std::pow(expected, 1 / 2.4) - 0.055;
          EXPECT_EQ(int(img.rgba[(std::size_t(y) * 4 + x) * 4 + ch]), int(std::lround(encoded * 255.0)))
              << (srgb ? "sRGB" : "data") << " texture, pixel (" << x << ", " << y << ") channel " << ch;
        }
      }
    }
  }
  std::filesystem::remove(png);
}

TEST(GBuffer, RoundToHalfMatchesHandComputedValues) {
  EXPECT_EQ(cs::roundToHalf(1.0), 1.0);
  EXPECT_EQ(cs::roundToHalf(1.0 + std::ldexp(1.0, -11)), 1.0);                            // tie: to even
  EXPECT_EQ(cs::roundToHalf(1.0 + 3 * std::ldexp(1.0, -11)), 1.0 + std::ldexp(1.0, -9));  // tie: to even (up)
  EXPECT_EQ(cs::roundToHalf(1.0 + 0.6 * std::ldexp(1.0, -10)), 1.0 + std::ldexp(1.0, -10));
  EXPECT_EQ(cs::roundToHalf(-3.14159), -3.140625);  // 3 + 9/64... nearest
  EXPECT_EQ(cs::roundToHalf(65504.0), 65504.0);
  EXPECT_EQ(cs::roundToHalf(65519.0), 65504.0);
  EXPECT_TRUE(std::isinf(cs::roundToHalf(65520.0)));
  EXPECT_EQ(cs::roundToHalf(std::ldexp(1.0, -24)), std::ldexp(1.0, -24));  // the smallest subnormal
  EXPECT_EQ(cs::roundToHalf(std::ldexp(1.0, -25)), 0.0);                   // tie between 0 and it: to even
  EXPECT_EQ(cs::roundToHalf(std::ldexp(3.0, -26)), std::ldexp(1.0, -24));
  EXPECT_EQ(cs::unorm8(0.5), 128);  // 127.5 rounds away from zero
  EXPECT_EQ(cs::unorm8(0.2), 51);
  EXPECT_EQ(cs::unorm8(-1.0), 0);
  EXPECT_EQ(cs::unorm8(2.0), 255);
}

// Every G-buffer value is exactly what its format can hold, and the nearest such value to the exact one.
TEST(GBuffer, AttachmentsHoldTheNearestValueOfTheirFormat) {
  const fw::scene::Scene s = test_scenes::colouredLightsScene();
  const cs::ReferenceImage frame = cs::renderReference(s, {.width = 96, .height = 64, .lighting = false});
  std::size_t covered = 0;
  for (std::size_t p = 0; p < frame.coverage.size(); ++p) {
    if (!frame.coverage[p]) {
      EXPECT_EQ(frame.gbuffer.position[p], glm::vec4(0.0f));
      EXPECT_EQ(frame.gbuffer.depth[p], 1.0f);
      continue;
    }
    ++covered;
    for (int k = 0; k < 3; ++k) {
      // RGBA32F: the float nearest the exact value, within half a float step (2^-24 relative).
      const double exact = frame.worldPosition[p][k], stored = frame.gbuffer.position[p][k];
      EXPECT_LE(std::abs(stored - exact), std::ldexp(std::abs(exact), -24) * (1 + 1e-12));
      EXPECT_LE(std::abs(double(frame.gbuffer.normal[p][k]) - frame.normal[p][k]),
                std::ldexp(std::abs(frame.normal[p][k]), -24) * (1 + 1e-12));
      // RGBA16F albedo: a half value, the nearest to the clamped exact one, within half a half step.
      const double albedo = std::clamp(frame.albedo[p][k], 0.0, 1.0), half = frame.gbuffer.albedo[p][k];
      EXPECT_EQ(cs::roundToHalf(half), half);
      const double halfStep = std::ldexp(1.0, std::max(int(std::floor(std::log2(albedo + 1e-300))), -14) - 11);
      EXPECT_LE(std::abs(half - albedo), halfStep * (1 + 1e-12));
    }
    EXPECT_EQ(frame.gbuffer.position[p].w, 1.0f);
    EXPECT_EQ(frame.gbuffer.albedo[p][3], float(cs::roundToHalf(frame.specular[p])));
    EXPECT_EQ(frame.gbuffer.normal[p].w, float(frame.shininess[p]));
  }
  EXPECT_GT(covered, frame.coverage.size() / 4);
}

// Deferred shading lights the G-buffer's rounded values: its views are the stored values (the
// albedo view is the stored half, encoded), and its composite stays within the image tolerance
// (docs/rendering.md) of the exact (forward) one, so one GPU image can be held to either.
TEST(GBuffer, ShadingFromTheGBufferMatchesExactShadingWithinTolerance) {
  const fw::scene::Scene s = test_scenes::colouredLightsScene();
  const cs::ReferenceImage exact = cs::renderReference(s, {.width = 160, .height = 120});
  const cs::ReferenceImage deferred = cs::renderReference(s, {.width = 160, .height = 120, .fromGBuffer = true});
  const fw::scene::Image8 albedo = cs::viewImage(deferred, cs::View::Albedo);
  for (std::size_t p = 0; p < deferred.coverage.size(); ++p) {
    if (!deferred.coverage[p]) continue;
    for (int k = 0; k < 3; ++k) {
      const double stored = deferred.gbuffer.albedo[p][k];
      ASSERT_EQ(int(albedo.rgba[4 * p + k]), int(std::lround(cs::srgbEncode(stored) * 255.0))) << "pixel " << p;
    }
  }
  const glm::u8vec3 clear = cs::clearColor8(s.render.clearColor);
  for (cs::View v : {cs::View::Composite, cs::View::Albedo, cs::View::Normal, cs::View::Position, cs::View::Depth}) {
    EXPECT_TRUE(test_images::imagesMatch(cs::viewImage(deferred, v), cs::viewImage(exact, v), exact.coverage, clear, {},
                                         std::string(cs::viewName(v))));
  }
}

// The mirror rule (docs/rendering.md): scale (-1, 1, 1) flips the winding, and the reference flips the front-face
// rule with it, so the cube still shows its outside: every visible normal faces the camera, and it
// covers exactly the pixels of the same cube without the mirror (the same set in space).
TEST(Mirror, MirroredInstanceShowsItsOutsideFaces) {
  const glm::mat4 rotation = glm::rotate(glm::mat4(1.0f), glm::radians(25.0f), glm::vec3(0.3f, 1.0f, 0.2f));
  const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
  cs::ReferenceImage frames[2];
  for (int i = 0; i < 2; ++i) {
    fw::scene::Scene s = test_scenes::scene({{"cube", test_scenes::unitCube()}},
                                            {test_scenes::instance("cube", i == 0 ? rotation : rotation * mirror)});
    s.camera = camera({1.6f, 1.2f, 2.4f}, {0.0f, 0.0f, 0.0f}, 45.0f);
    frames[i] = cs::renderReference(s, {.width = 120, .height = 90, .lighting = false});
  }
  const cs::ReferenceImage& mirrored = frames[1];
  std::size_t covered = 0;
  for (std::size_t p = 0; p < mirrored.coverage.size(); ++p) {
    ASSERT_EQ(mirrored.coverage[p], frames[0].coverage[p]) << "pixel " << p;
    if (!mirrored.coverage[p]) continue;
    ++covered;
    const double facing = glm::dot(mirrored.normal[p], mirrored.camera.position - mirrored.worldPosition[p]);
    ASSERT_GT(facing, 0.0) << "pixel " << p << " shows an inside face";
  }
  EXPECT_GT(covered, mirrored.coverage.size() / 10);
  EXPECT_TRUE(test_images::imagesMatch(cs::viewImage(frames[1], cs::View::Normal),
                                       cs::viewImage(frames[0], cs::View::Normal), frames[0].coverage,
                                       cs::clearColor8(glm::vec3(frames[0].clearColor)), {1, 1.0, 0.0}, "normal"));
}

// The same through the scene file: scenes/checks/mirrored.json mirrors a cube and a cone by
// "scale": [-1, 1, 1] and a torus by [1, -1, 1]; each is symmetric under its mirror, so undoing the
// mirrors (world * S, S * S = I) gives the same surfaces: the depth views must agree within the
// image tolerance (docs/rendering.md; inside faces lie behind the outside ones) and the normals
// nearly (only the tessellation differs, which moves interpolated normals by up to ~20 steps; an inside face's
// normal would point the other way).
TEST(Mirror, MirroredSceneFileLooksLikeItsUnmirroredTwin) {
  const fw::scene::Scene mirrored =
      fw::scene::loadScene(std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes" / "checks" / "mirrored.json");
  fw::scene::Scene twin = mirrored;
  int undone = 0;
  for (fw::scene::Instance& inst : twin.techniques[0].instances) {
    if (inst.id.rfind("mirrored-", 0) != 0) continue;
    ASSERT_LT(glm::determinant(glm::mat3(inst.world)), 0.0f) << inst.id;
    const glm::vec3 flip = inst.id == "mirrored-torus" ? glm::vec3(1, -1, 1) : glm::vec3(-1, 1, 1);
    inst.world = inst.world * glm::scale(glm::mat4(1.0f), flip);
    ++undone;
  }
  ASSERT_EQ(undone, 3);
  const cs::Options options{.width = 160, .height = 120, .lighting = false};
  const cs::ReferenceImage a = cs::renderReference(mirrored, options), b = cs::renderReference(twin, options);
  const glm::u8vec3 clear = cs::clearColor8(mirrored.render.clearColor);
  EXPECT_TRUE(test_images::imagesMatch(cs::viewImage(a, cs::View::Depth), cs::viewImage(b, cs::View::Depth), b.coverage,
                                       clear, {}, "depth"));
  std::size_t both = 0;
  for (std::size_t p = 0; p < a.coverage.size(); ++p) {
    if (!a.coverage[p] || !b.coverage[p]) continue;
    ++both;
    ASSERT_GT(glm::dot(a.normal[p], b.normal[p]), 0.8) << "pixel (" << p % 160 << ", " << p / 160 << ")";
  }
  EXPECT_GT(both, a.coverage.size() / 4);
}

// Light is additive: with ambient 0, the linear image of lights A and B together equals the sum of
// the images of A alone and B alone, pixel by pixel (before clamping and encoding).
TEST(Lighting, TwoLightsImageIsTheSumOfEachLightsImage) {
  fw::scene::Scene both = test_scenes::colouredLightsScene();
  both.lights.points.resize(2);
  fw::scene::Scene onlyA = both, onlyB = both;
  onlyA.lights.points = {both.lights.points[0]};
  onlyB.lights.points = {both.lights.points[1]};
  const cs::Options options{.width = 96, .height = 64};
  const cs::ReferenceImage ab = cs::renderReference(both, options);
  const cs::ReferenceImage a = cs::renderReference(onlyA, options);
  const cs::ReferenceImage b = cs::renderReference(onlyB, options);
  std::size_t litByA = 0, litByB = 0, covered = 0;
  for (std::size_t p = 0; p < ab.coverage.size(); ++p) {
    if (!ab.coverage[p]) continue;
    ++covered;
    for (int k = 0; k < 3; ++k) {
      const double sum = a.linear[p][k] + b.linear[p][k];
      EXPECT_NEAR(ab.linear[p][k], sum, 1e-12 * (1.0 + sum)) << "pixel " << p << " channel " << k;
    }
    litByA += glm::length(a.linear[p]) > 0.01;
    litByB += glm::length(b.linear[p]) > 0.01;
  }
  ASSERT_GT(litByA, covered / 10) << "set-up: light A should reach many pixels";
  ASSERT_GT(litByB, covered / 10) << "set-up: light B should reach many pixels";
}

// The per-tile culling skips only lights whose term is exactly zero: with 200 small lights the
// culled and the brute-force images are bit-identical.
TEST(Lighting, TileCullingChangesNoBit) {
  fw::scene::Scene s = test_scenes::colouredLightsScene();
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pos(-3.0f, 3.0f), height(0.05f, 1.5f), radius(0.2f, 1.5f), colour(0.2f, 1.0f);
  for (int i = 0; i < 200; ++i) {
    s.lights.points.push_back(test_scenes::light({pos(rng), height(rng), pos(rng)},
                                                 {colour(rng), colour(rng), colour(rng)}, 1.0f, radius(rng)));
  }
  cs::Options options{.width = 100, .height = 70};
  const cs::ReferenceImage culled = cs::renderReference(s, options);
  options.cullLights = false;
  const cs::ReferenceImage brute = cs::renderReference(s, options);
  for (std::size_t p = 0; p < culled.linear.size(); ++p) {
    ASSERT_EQ(culled.linear[p], brute.linear[p]) << "pixel " << p;
  }
}

// The same frame on 1 thread and on 4 is bit-identical (no races, no order dependence).
TEST(Threads, OneAndFourThreadsGiveTheSameFrame) {
  const fw::scene::Scene s = test_scenes::colouredLightsScene();
  cs::Options options{.width = 77, .height = 51, .threads = 1};
  const cs::ReferenceImage one = cs::renderReference(s, options);
  options.threads = 4;
  const cs::ReferenceImage four = cs::renderReference(s, options);
  EXPECT_TRUE(
      test_images::imagesEqual(cs::viewImage(four, cs::View::Composite), cs::viewImage(one, cs::View::Composite)));
  for (std::size_t p = 0; p < one.linear.size(); ++p) ASSERT_EQ(one.linear[p], four.linear[p]) << "pixel " << p;
}

}  // namespace
