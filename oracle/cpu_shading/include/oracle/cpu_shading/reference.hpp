// oracle::cpu_shading: the CPU shading reference. Renders a fw::scene::Scene in double precision
// by the rules the Vulkan renderers follow, sharing no code with them but the scene data, so that a
// wrong projection, a wrong fill rule, a wrong sampler or a wrong lighting loop on the GPU side shows
// up as a difference (`testbed reference`, `testbed check-render`, tests/render, tests/oracle).
//
//   const ReferenceImage image = renderReference(scene, {.width = 640, .height = 480});
//   const fw::scene::Image8 png = viewImage(image, View::Composite);
//
// What it does, step by step (each step names the Vulkan rule it reproduces):
// 1. Camera: its own right-handed look-at view and a perspective projection into Vulkan clip space
//    (Y down, depth 0..1), built from the camera's basis (scene::Camera::basis()) by the formulas in
//    ReferenceCamera below (never through scene::Camera::view()/projection(), glm's matrices, so
//    that a wrong library matrix is caught).
// 2. Vertices: world = instance.world, normals by the inverse transpose of its 3x3 part (not
//    normalised per vertex: the fragment normalises after interpolation, as forward.frag does).
// 3. Clipping in homogeneous space: 0 <= z <= w (near and far) and a guard band |x|, |y| <= 4w
//    (outside the viewport, so it changes no pixel; it bounds the fixed-point coordinates).
// 4. Viewport: x_f = (x/w + 1) W/2, y_f = (y/w + 1) H/2, z_f = z/w; x_f, y_f snapped to 1/256 pixel
//    (VkPhysicalDeviceLimits::subPixelPrecisionBits = 8 on lavapipe and NVIDIA).
// 5. Culling: Vulkan's signed area a = -1/2 sum(x_i y_{i+1} - x_{i+1} y_i) in framebuffer coordinates;
//    a > 0 is front-facing (VK_FRONT_FACE_COUNTER_CLOCKWISE), back faces and zero-area triangles are
//    culled (VK_CULL_MODE_BACK_BIT). The mirror rule (docs/rendering.md): an instance whose world matrix has a
//    negative determinant flips its winding, so for it a < 0 is front-facing.
// 6. Coverage: a pixel (x, y) is covered when its centre (x + 0.5, y + 0.5) is inside the triangle, in
//    exact integer arithmetic on the snapped coordinates; a centre exactly on an edge counts only for
//    a top edge (horizontal, interior below) or a left edge (the top-left rule).
// 7. Attributes: screen-space barycentrics for depth (z_f is linear in screen space), perspective-
//    correct ones (divided by w, renormalised) for world position, normal and uv; both computed from
//    the unsnapped positions (lavapipe does so: with the snapped ones, minified textures picked other
//    texels at 0.5% of the pixels of shapes.json at 96x64, up to 202 steps off; now at most 1 step).
//    NVIDIA computes them from the snapped positions (checks/grazing on an H200: 57-62 pixels beyond
//    2 steps at 128x96 against the unsnapped reference, as many as the two references differ by), and
//    Vulkan leaves the choice to the implementation; Options::snappedInterpolation renders that
//    alternative, which check-render and the report accept beside the reference (docs/rendering.md).
// 8. Depth: the fragment depth rounded to float (D32_SFLOAT) passes when less than the stored value
//    (VK_COMPARE_OP_LESS, cleared to 1.0); so the first of equal-depth fragments wins, as in draw order.
// 9. Textures: the first texture of an instance (white when it has none), as gpu::createSampler sets
//    it: linear min/mag filter, repeat addressing, maxLod 0 (always level 0), sRGB textures ("C")
//    decoded per texel by the exact IEC 61966-2-1 curve before filtering, data textures ("D") as
//    byte/255. albedo = sample.rgb * instance colour.
// 10. G-buffer (docs/rendering.md, "G-buffer"; 40 bytes per pixel): position RGBA32F (xyz, w = 1), normal
//    RGBA32F (unit normal, w = shininess), albedo RGBA16F (linear albedo clamped to [0, 1], a = specular
//    intensity), as shaders/deferred/gbuffer.frag stores them, depth D32; every value rounded as that
//    format stores it (float: to nearest; half: to nearest even, roundToHalf). Pixels nothing covers
//    keep the clear values: all zero, depth 1. A half keeps 11 significant bits at every brightness,
//    so the GPU's float albedo (a decoded, filtered texel times the colour), a little off the exact
//    one, may round to the neighbouring half: 1/2048 of the value, far below one 8-bit step of
//    any view, lit or not (the 8-bit linear albedo this replaced cost dark colours up to 3 steps).
// 11. Lighting: shaders/include/lighting.glsl's formula in double. The forward renderer lights the
//    exact interpolated values; a deferred renderer lights what its G-buffer stored, which
//    Options::fromGBuffer selects. A light is skipped only where the formula is exactly zero (beyond
//    its radius, tested conservatively per 16x16 tile and per pixel).
// 12. Output (lighting.glsl "Output"): composite and albedo clamped to [0, 1], sRGB-encoded, then
//    round(255 v); data views (normal, position, depth, specular) linear; background
//    round(255 * clearColor); alpha 255. The position view maps each axis over the scene's bounds
//    B = fw::scene::sceneBounds(scene) (the same float box the GPU gets in its uniforms):
//    (x_k - B.min_k) / (B.max_k - B.min_k) in double, 0.5 where B.max_k == B.min_k
//    (shaders/include/position_view.glsl documents the GPU side).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fw/scene/scene.hpp"
#include "oracle/cpu_shading/compare.hpp"

namespace oracle::cpu_shading {

/// The views (docs/rendering.md). The mappings (the GPU's shaders/include/forward_interface.glsl):
enum class View {
  Composite,  ///< the lit frame, sRGB-encoded
  Albedo,     ///< texture * instance colour, unlit, sRGB-encoded
  Normal,     ///< N * 0.5 + 0.5 (world space), linear
  Position,   ///< world position over the scene's bounds (step 12), linear
  Depth,      ///< (z_view - near) / (far - near) as grey, linear
  Specular,   ///< the G-buffer's specular intensity (albedo alpha byte) as grey, linear
};

/// "composite" | "albedo" | "normal" | "position" | "depth" | "specular".
[[nodiscard]] const std::vector<std::string>& viewNames();
/// The view named `name`; throws fw::Error listing the names otherwise.
[[nodiscard]] View parseView(std::string_view name);
/// The name of `view`.
[[nodiscard]] std::string_view viewName(View view);

/// The reference camera: view and projection built here from the camera's fields.
///   view:  f = normalize(target - position), s = normalize(f x up), u = s x f;
///          rows s, u, -f, translated by -position (right-handed, looking down -Z).
///   proj:  with t = tan(fovY / 2), a = width / height, n = near, F = far:
///          x_c = x_v / (a t),  y_c = -y_v / t (Vulkan's Y points down),
///          z_c = (F z_v + F n) / (n - F),  w_c = -z_v   (so z_c / w_c is 0 at the near plane, 1 at far).
struct ReferenceCamera {
  glm::dmat4 view{1.0};        ///< world -> view
  glm::dmat4 projection{1.0};  ///< view -> Vulkan clip space
  glm::dvec3 position{0.0};    ///< the camera position (for V and the depth view)
  double nearPlane = 0.1;      ///< near distance
  double farPlane = 100.0;     ///< far distance
  std::uint32_t width = 1;     ///< framebuffer width
  std::uint32_t height = 1;    ///< framebuffer height

  /// Builds it from `camera` for a width x height framebuffer (aspect = width / height).
  [[nodiscard]] static ReferenceCamera make(const fw::scene::Camera& camera, std::uint32_t width, std::uint32_t height);
  /// projection * view.
  [[nodiscard]] glm::dmat4 clipFromWorld() const { return projection * view; }
  /// Framebuffer coordinates (pixels, y down, (0, 0) the top-left corner of the top-left pixel) and
  /// z_f of a world point in front of the camera.
  [[nodiscard]] glm::dvec3 framebufferPosition(glm::dvec3 world) const;
};

/// How to render.
struct Options {
  std::uint32_t width = 320;   ///< framebuffer width (1..16384)
  std::uint32_t height = 240;  ///< framebuffer height (1..16384)
  /// Shade (and derive every view) from the G-buffer's stored, rounded values, as a deferred
  /// renderer does; false: from the exact interpolated values, as the forward renderer does.
  bool fromGBuffer = false;
  /// Compute the lit composite (the costly part); false leaves ReferenceImage::linear empty.
  bool lighting = true;
  /// Skip, per 16x16 tile, the lights that cannot reach its points (where the formula is exactly 0);
  /// false evaluates every light at every pixel (the test that the culling loses nothing).
  bool cullLights = true;
  /// Barycentrics for attributes and depth from the snapped (1/256 pixel) positions, as NVIDIA
  /// interpolates; false: from the unsnapped ones, as lavapipe does (step 7).
  bool snappedInterpolation = false;
  /// Worker threads; 0: std::thread::hardware_concurrency().
  unsigned threads = 0;
};

/// The G-buffer as its formats (docs/rendering.md, step 10) store it, per pixel, rows top first.
struct GBuffer {
  std::uint32_t width = 0;          ///< its width
  std::uint32_t height = 0;         ///< its height
  std::vector<glm::vec4> position;  ///< RGBA32F: xyz world position, w = 1 (0: background)
  std::vector<glm::vec4> normal;    ///< RGBA32F: unit normal, w = shininess
  std::vector<glm::vec4> albedo;    ///< RGBA16F values: linear albedo, a = specular intensity
  std::vector<float> depth;         ///< D32_SFLOAT: z_f (1 where nothing was drawn)
};

/// What the reference renders: the G-buffer, the exact per-pixel values and the linear composite.
struct ReferenceImage {
  std::uint32_t width = 0;                ///< framebuffer width
  std::uint32_t height = 0;               ///< framebuffer height
  Options options;                        ///< how it was rendered
  ReferenceCamera camera;                 ///< the camera it used
  glm::dvec3 clearColor{0.0};             ///< the scene's clear colour
  fw::scene::Bounds bounds;               ///< fw::scene::sceneBounds (the position view's range)
  std::vector<std::uint8_t> coverage;     ///< 1 where a triangle wrote the pixel
  GBuffer gbuffer;                        ///< the G-buffer (always filled)
  std::vector<glm::dvec3> worldPosition;  ///< exact interpolated world position (covered pixels)
  std::vector<glm::dvec3> normal;         ///< exact re-normalised world normal
  std::vector<glm::dvec3> albedo;         ///< exact linear albedo (sample * colour)
  std::vector<double> specular;           ///< the instance's specular intensity
  std::vector<double> shininess;          ///< the instance's shininess
  /// The lit colour before clamping and encoding (ambient * albedo + sum over lights), covered
  /// pixels only (background: the clear colour); empty unless Options::lighting.
  std::vector<glm::dvec3> linear;
  std::uint64_t trianglesDrawn = 0;  ///< fan triangles that survived clipping and culling
};

/// Renders `scene` (throws fw::Error on a bad size, a missing model/texture or an unreadable texture).
[[nodiscard]] ReferenceImage renderReference(const fw::scene::Scene& scene, const Options& options);

/// The 8-bit image of one view of `reference` (Composite needs Options::lighting).
[[nodiscard]] fw::scene::Image8 viewImage(const ReferenceImage& reference, View view);

/// The sRGB transfer function (IEC 61966-2-1) of one channel, linear -> encoded; `c` in [0, 1].
[[nodiscard]] double srgbEncode(double c);
/// Its inverse, encoded -> linear.
[[nodiscard]] double srgbDecode(double v);
/// `v` rounded to the nearest half-float value (round to nearest even; +-inf beyond 65504).
[[nodiscard]] double roundToHalf(double v);
/// round(255 * clamp(v, 0, 1)): what an 8-bit UNORM target stores.
[[nodiscard]] std::uint8_t unorm8(double v);

}  // namespace oracle::cpu_shading
