// fw::render::DeferredRenderer: the deferred modes of DESIGN.md over a borrowed GpuScene. Every mode
// starts with the same G-buffer pass (shaders/deferred/gbuffer.*: position, normal, albedo +
// specular and depth of every visible surface at once, layout below) and ends with a full-screen
// triangle into the target that applies the same view and encoding rules (viewOutput() in
// deferred_interface.glsl). Every light term is lighting.glsl's pointLightContribution, unchanged.
//
//   mode "deferred": the full-screen triangle (fullscreen.vert + lighting.frag) reads each pixel's
//   texel and loops over ALL lights, or writes one of the views. Passes marked: "gbuffer", "lighting".
//
//   mode "deferred-tiled" (TiledLighting, shaders/deferred/tiled_coarse.comp + tiled.comp, the
//   shared test in shaders/include/tile_cull.glsl): two compute passes over the same conservative
//   light-vs-tile test. A tile's bounds are the min/max view depth zView = -(view * s).z of its covered
//   stored points s (background excluded; shared atomics on order-preserving keys of the floats) and
//   their world box [lo, hi] (per-axis min/max of s; max|s_i| follows from it); its volume
//   is four world-space planes from M = proj * view with rows r_i (a point p is inside the NDC x range
//   [a, b] iff (r_0 - a r_3).(p,1) >= 0 and (b r_3 - r_0).(p,1) >= 0, the same with r_1 for y),
//   normalised so that plane.(c,1) is a signed distance, plus the slab zMin <= zView <= zMax, plus the
//   box. A light (centre c, radius R) is kept unless it lies wholly beyond one of them: dist(c) >=
//   -(R + pad) for each plane, [zView(c) - R - pad, zView(c) + R + pad] meets [zMin, zMax] and
//   |c - clamp(c, lo, hi)| <= R + pad (the box holds the stored points themselves, so only the
//   distance's own rounding needs the pad; the box is what drops small lights hovering over a flat
//   floor whose deep depth slab, at a grazing angle, would keep them). This can only keep
//   extra lights: a light reaches a stored point s only when |c - s| < R (the window is exactly 0
//   beyond R), and s, the half-float rounding of a point on a pixel centre of the tile, strays at most
//   sqrt(3) 2^-11 max|s_i| outside the tile's planes; pad = 2^-9 max|s_i| over the tile + 2^-16 (|c| + R)
//   covers that and the test's own float rounding (pixel centres lie half a pixel inside the tile's
//   edges, which absorbs the interpolation error).
//     1. tiled_coarse.comp, one workgroup per 128x128-pixel coarse tile (8x8 tiles): the coarse
//        tile's bounds over all its pixels, then every light tested against the coarse volume; the
//        kept indices go to the coarse tile's list in a storage buffer (ceil(w/128) ceil(h/128)
//        counts, then kCoarseCapacity = 8192 entries per coarse tile). Where more lights are kept,
//        only the count is stored and the fine pass tests ALL lights for that coarse tile instead.
//     2. tiled.comp, one 16x16 workgroup per tile (ceil(w/16) x ceil(h/16): threads beyond the image
//        edge take part in the barriers only, so any size works, 333x217 included): the tile's
//        bounds, then its coarse tile's list culled with the same test in chunks of 256 (one per
//        thread) into a 256-entry shared list of the kept lights themselves (position, radius,
//        colour, intensity: the pixels read shared memory, not the light buffer), the tile shades
//        with that list, then the next chunk reuses it, so the list can never overflow and no light
//        is dropped at any count.
//   Two levels lose nothing: a coarse tile's stored points include each of its tiles', so its depth
//   slab contains theirs, its planes enclose theirs and its pad is at least theirs; any light the
//   fine test keeps, the coarse test kept. Each pixel skips a listed light where the formula is
//   exactly 0 (|c - x| >= 1.0001 R: q = d / R > 1 despite division rounding; light_reach.glsl): per
//   window of 32 listed lights it sets a bit for each light that may reach it, then loops over its
//   set bits, not an `if` around the formula (a SIMD CPU device such as lavapipe runs both sides of
//   an `if` under a lane mask, but leaves a loop once no lane needs it: a group of pixels pays the
//   formula about as often as the most lights reaching one of its pixels, not once per light of the
//   tile), and
//   stores its LINEAR lit value (ambient * albedo + its tile's lights) in an RGBA32F storage image
//   (the lit image: storage support for RGBA32F is mandatory, the target's format may have none);
//   the last pass (resolve.frag) encodes it with viewOutput(). Passes marked: "gbuffer", "lighting"
//   (both computes), "resolve".
//
//   mode "deferred-volumes" (VolumeLighting, shaders/deferred/light_volume.* + volume_ambient.frag +
//   volume_tiles.comp + volume_cull.comp): first (composite view, with lights) the light cull, two
//   computes: one thread per 16x16-pixel tile reduces the world box of its stored points, then one
//   thread per light tests its sphere against the boxes of the tiles its projection can touch
//   (volume_tiles.glsl, lightReachesAStoredPoint: the rectangle of the projected corners of its
//   padded bounding box, grown by a pixel, or every tile where a corner is not in front of the camera)
//   and writes one answer per light; a light that reaches no stored point (hovering over a floor,
//   hidden, off screen) collapses its proxy outside the clip volume, so it costs no fragment. Then
//   a render pass into a LINEAR accumulation image (RGBA32F where the device blends it, else
//   RGBA16F; never the 8-bit target, whose sRGB-encoded bytes must not be summed), cleared to 0:
//   a full-screen triangle writes ambient * albedo per covered pixel, then one instanced sphere proxy
//   per light (lightProxy(): an indexed icosahedron whose inscribed radius is >= 1, scaled by the
//   light's radius, so it covers the whole light sphere) adds that light's term for its pixel's
//   texel, blend ONE + ONE. The proxies draw their BACK faces only (front faces culled): a pixel's
//   camera ray leaves a convex proxy exactly once, so each pixel gets at most one fragment per light,
//   wherever the camera is, inside the volume included, and every surface point inside the light
//   sphere lies before that exit point on its ray. Where the device has depthClamp, the pass also
//   binds the G-buffer's depth (borrowed, LOADed, never written) and the proxies use the G-buffer's
//   projection with depth clamped instead of clipped, depth test GREATER_OR_EQUAL with early
//   fragment tests: only exits at or behind the stored surface survive (an exit in front of it
//   means the surface is outside the proxy, so unlit); the proxy depth is pushed back by 2^-16 in
//   NDC so the rounding of the two rasterisations cannot reject a surface just before the exit (this
//   only keeps extra fragments); exits beyond the far plane clamp to 1 >= any stored depth, so a
//   volume cut by it still lights the surfaces in front; exits nearer than the near plane clamp to 0
//   and have no stored surface before them. Without depthClamp: no depth test and z_clip = w - near
//   (the infinite-far-plane projection; near clips, far never does). A fragment whose texel is
//   beyond the radius (light_reach.glsl, exactly 0 there) is discarded before the other fetches;
//   the light reaches the fragment shader as flat values from the vertex shader, not as an index.
//   The last pass (resolve.frag) encodes the sum with viewOutput(); the views other than composite
//   skip the lights. Passes marked: "gbuffer", "lighting" (the cull and the accumulation pass), "resolve".
//
// Both lit images hold linear values in float; the resolve is the only place a value is encoded, as
// lighting.frag does, so the three modes differ only in the order in which float terms are summed.
//
// G-buffer layout (also in shaders/include/deferred_interface.glsl):
//   attachment 0  position RGBA16F  xyz = world position,    w = 1 where drawn, 0 = background
//   attachment 1  normal   RGBA16F  xyz = unit world normal,  w = shininess (Blinn-Phong exponent)
//   attachment 2  albedo   RGBA8    rgb = linear albedo,      a = specular intensity
//   attachment 3  depth    D32      (left in DEPTH_STENCIL_ATTACHMENT_OPTIMAL for the overlay)
// The depth view is computed from the stored position (as the CPU reference's fromGBuffer does).
//
// Lights live in a storage buffer per frame slot, sized for the scene's count (no fixed array);
// setLights() with more lights re-allocates that buffer and re-points the descriptor, never the
// pipelines. Mirrored instances (negative determinant) use a second G-buffer pipeline whose front
// face is clockwise.
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"
#include "fw/core/render_target.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/render_pass.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/deferred_frame.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/render/tiled_lighting.hpp"
#include "fw/render/volume_lighting.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

class DeferredRenderer final : public Renderer {
 public:
  /// The G-buffer attachments (render pass attachment indices).
  static constexpr std::uint32_t kPosition = 0, kNormal = 1, kAlbedo = 2, kDepth = 3;

  /// Builds the passes and pipelines of `mode` ("deferred", "deferred-tiled", "deferred-volumes") for `target` over `scene` (both must
  /// outlive the renderer); throws fw::Error for a mode it does not implement.
  DeferredRenderer(const core::Context& context, const GpuScene& scene, core::RenderTarget& target,
                   std::string mode = "deferred", std::uint32_t framesInFlight = 2,
                   DebugView view = DebugView::Composite);

  void prepareTarget() override;
  void update(std::uint32_t frameIndex, const scene::Camera& camera) override;
  void record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex) override;
  void setView(DebugView view) override { view_ = view; }
  [[nodiscard]] DebugView view() const override { return view_; }
  [[nodiscard]] std::string_view mode() const override { return mode_; }
  [[nodiscard]] const core::Image& depth() const override { return gbuffer_.attachment(kDepth); }

  /// Replaces the lights (any count); a frame slot's buffer grows at its next update() if needed.
  void setLights(const scene::Lights& lights) { frame_.setLights(lights); }
  /// The G-buffer pass (attachment(kPosition) ... attachment(kDepth) after a record()).
  [[nodiscard]] const gpu::RenderPass& gbufferPass() const { return gbuffer_; }
  /// Bytes of frame slot `frameIndex`'s light buffer (header + lights).
  [[nodiscard]] VkDeviceSize lightBufferSize(std::uint32_t frameIndex) const { return frame_.lightBufferSize(frameIndex); }

 private:
  void bindGBuffer();  // points the lighting set at the current G-buffer images

  const core::Context& context_;
  const GpuScene& scene_;
  core::RenderTarget& target_;
  std::string mode_;
  DebugView view_;
  DeferredFrame frame_;  // set 0: uniforms + lights, per frame slot

  gpu::RenderPass gbuffer_;
  gpu::RenderPass lighting_;
  gpu::DescriptorSetLayout gbufferLayout_; // set 1 of the lighting pass: the three G-buffer textures
  gpu::DescriptorSetLayout litLayout_;     // set 2 of the resolve (tiled, volumes): the lit image
  gpu::Pipeline gbufferPipeline_;
  gpu::Pipeline gbufferMirroredPipeline_;
  gpu::Pipeline lightingPipeline_;
  gpu::DescriptorSet gbufferSet_;
  gpu::DescriptorSet litSet_;
  core::DeviceHandle<VkSampler> sampler_;
  std::vector<std::uint32_t> lightCounts_;      // per frame slot: the lights its update() wrote
  std::optional<TiledLighting> tiled_;          // mode deferred-tiled
  std::optional<VolumeLighting> volumes_;       // mode deferred-volumes
  VkImageView boundPosition_ = VK_NULL_HANDLE;  // the G-buffer image gbufferSet_ points at
  VkImageView boundLit_ = VK_NULL_HANDLE;       // the lit image litSet_ points at
};

}  // namespace fw::render
