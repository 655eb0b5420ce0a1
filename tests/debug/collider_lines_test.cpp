// ColliderLines on the device: a known box drawn offscreen through the Overlay pass lies on its
// projected edges (every edge's ends and middle have a lit pixel within 1 px, no lit pixel is
// farther than 2 px from every projected edge), green when free and red in contact; behind a wall
// the depth modes hide (tested), show (x-ray) or dim exactly the occluded pixels (hidden-line),
// with one line mask; each frame in flight receives exactly what changed since it was last
// written; a contact's witness crosses and normal arrow lie on their projected lines in their
// colours. The fixture fails on any validation message.
#include "flat_pipeline.hpp"
#include "vulkan_fixture.hpp"

#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "fw/core/buffer.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/debug/collider_lines.hpp"
#include "fw/debug/collider_show.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/render_pass.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <span>
#include <vector>

namespace {

using namespace fw;
using fw::collision::Collider;

constexpr std::uint32_t kW = 160, kH = 120;

class ColliderLinesTest : public test_vulkan::ValidatedContextTest {};

/// A camera looking at the origin: Vulkan clip space (y down, depth 0..1).
glm::mat4 viewProj(const glm::vec3& eye) {
  glm::mat4 proj = glm::perspectiveRH_ZO(glm::radians(50.0f), float(kW) / float(kH), 0.1f, 100.0f);
  proj[1][1] *= -1.0f;
  return proj * glm::lookAtRH(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
}

/// A box, rotated and sheared, well inside the view.
Collider knownBox() {
  glm::mat4 shear(1.0f);
  shear[1][0] = 0.3f;
  return Collider::obb({-1.0f, -0.6f, -0.8f}, {1.0f, 0.6f, 0.8f},
                       glm::rotate(glm::mat4(1.0f), 0.6f, glm::normalize(glm::vec3(1, 2, 0.5f))) * shear);
}

/// An offscreen kW x kH frame: a first pass (colour cleared to black, depth to 1) and the Overlay
/// pass over its colour and depth.
struct OverlayFrame {
  core::OffscreenTarget target;
  gpu::RenderPass first, overlay;

  explicit OverlayFrame(const core::Context& context)
      : target(context, VkExtent2D{kW, kH}, 1),
        first(context, gpu::RenderPassPreset::OffscreenColorDepth, target),
        overlay(context, gpu::RenderPassPreset::Overlay, target) {
    first.prepare(target);
    overlay.prepare(target, {&first.attachment(*first.depthAttachment())});
  }

  /// The pixels after the first pass (what `scene` records in it) and the overlay drawing `lines`.
  template <class Scene>
  std::vector<std::uint8_t> draw(const core::Context& context, const debug::ColliderLines& lines, const glm::mat4& clip,
                                 Scene&& scene) {
    context.submitImmediate([&](VkCommandBuffer cmd) {
      first.begin(cmd, 0);
      scene(cmd);
      gpu::RenderPass::end(cmd);
      overlay.begin(cmd, 0);
      lines.record(cmd, clip);
      gpu::RenderPass::end(cmd);
    });
    return target.readback(0);
  }
  /// The same over an empty first pass.
  std::vector<std::uint8_t> draw(const core::Context& context, const debug::ColliderLines& lines,
                                 const glm::mat4& clip) {
    return draw(context, lines, clip, [](VkCommandBuffer) {});
  }
};

/// A projected line in pixels (x right, y down, pixel (i, j) covering [i, i+1] x [j, j+1]).
struct Segment2 {
  glm::dvec2 a, b;
};

/// Pixel position of a world point.
glm::dvec2 project(const glm::mat4& clip, const glm::vec3& p) {
  const glm::dvec4 c = glm::dmat4(clip) * glm::dvec4(glm::dvec3(p), 1.0);
  EXPECT_GT(c.w, 0.0) << "a test point behind the camera";
  return {(c.x / c.w + 1.0) * 0.5 * kW, (c.y / c.w + 1.0) * 0.5 * kH};
}

double distanceToSegment(const glm::dvec2& p, const Segment2& s) {
  const glm::dvec2 ab = s.b - s.a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - s.a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (s.a + ab * t));
}

bool lit(const std::vector<std::uint8_t>& px, int x, int y) {
  if (x < 0 || y < 0 || x >= int(kW) || y >= int(kH)) return false;
  const std::size_t i = (std::size_t(y) * kW + std::size_t(x)) * 4;
  return px[i] != 0 || px[i + 1] != 0 || px[i + 2] != 0;
}

/// Expects every edge's ends and middle within 1 px of a lit pixel (its square), every lit pixel's
/// centre within `reach` px of some edge (2 for 1-pixel lines), and every lit pixel of colour `rgb`.
void expectLinesOnEdges(const std::vector<std::uint8_t>& px, const std::vector<Segment2>& edges,
                        const std::array<std::uint8_t, 3>& rgb, double reach = 2.0) {
  for (std::size_t e = 0; e < edges.size(); ++e) {
    for (const double t : {0.0, 0.5, 1.0}) {
      const glm::dvec2 p = edges[e].a + (edges[e].b - edges[e].a) * t;
      bool found = false;
      for (int dy = -1; dy <= 1 && !found; ++dy) {
        for (int dx = -1; dx <= 1 && !found; ++dx) found = lit(px, int(p.x) + dx, int(p.y) + dy);
      }
      EXPECT_TRUE(found) << "edge " << e << " at t = " << t << " (" << p.x << ", " << p.y << ") has no lit pixel near";
    }
  }
  int litCount = 0, far = 0, wrongColour = 0;
  for (int y = 0; y < int(kH); ++y) {
    for (int x = 0; x < int(kW); ++x) {
      if (!lit(px, x, y)) continue;
      ++litCount;
      double best = 1e9;
      for (const Segment2& s : edges) best = std::min(best, distanceToSegment({x + 0.5, y + 0.5}, s));
      if (best > reach) ++far;
      const std::size_t i = (std::size_t(y) * kW + std::size_t(x)) * 4;
      if (px[i] != rgb[0] || px[i + 1] != rgb[1] || px[i + 2] != rgb[2]) ++wrongColour;
    }
  }
  EXPECT_GT(litCount, 100);
  EXPECT_EQ(far, 0) << "lit pixels farther than " << reach << " px from every projected edge";
  EXPECT_EQ(wrongColour, 0);
}

/// The box's 12 edges, from its own world corners (collision module), projected in double.
std::vector<Segment2> projectedEdges(const glm::mat4& clip) {
  const auto corners = collision::toWorld(knownBox().asObb(), glm::dmat4(knownBox().world)).corners();
  std::vector<Segment2> edges;
  for (int k = 0; k < 8; ++k) {
    for (int i = 0; i < 3; ++i) {
      if ((k >> i) & 1) continue;
      edges.push_back({project(clip, glm::vec3(corners[k])), project(clip, glm::vec3(corners[k | (1 << i)]))});
    }
  }
  return edges;
}

TEST_F(ColliderLinesTest, ABoxsPixelsLieOnItsProjectedEdgesGreenFreeRedInContact) {
  OverlayFrame frame(*context);
  const glm::vec3 eye(3.0f, 2.5f, 5.0f);
  const glm::mat4 clip = viewProj(eye);

  debug::ColliderShow show;
  show.set(0, knownBox());
  show.setView(eye, kH / glm::radians(50.0));
  show.update();
  debug::ColliderLines lines(*context, frame.overlay, 1);
  lines.upload(show, 0);
  const std::vector<Segment2> edges = projectedEdges(clip);
  ASSERT_EQ(edges.size(), 12u);
  expectLinesOnEdges(frame.draw(*context, lines, clip), edges, {0, 255, 0});

  show.setContact(0, true);
  show.update();
  lines.upload(show, 0);
  expectLinesOnEdges(frame.draw(*context, lines, clip), edges, {255, 0, 0});
}

// Thick lines 5 px wide: every edge's ends and middle lit, the pixels 1.5 px to either side of each
// middle lit too, and nothing lit farther than the quad's reach from its edge (a cap corner is
// 2.5 sqrt 2 = 3.54 px from the segment's end; plus 1 px for the pixel grid).
TEST_F(ColliderLinesTest, ThickLinesCoverTheirWidthAroundTheProjectedEdges) {
  OverlayFrame frame(*context);
  const glm::mat4 clip = viewProj({3.0f, 2.5f, 5.0f});
  debug::ColliderShow show;
  show.set(0, knownBox());
  show.update();
  debug::ColliderLines lines(*context, frame.overlay, 1);
  lines.upload(show, 0);
  lines.setLineWidth(5.0f);
  const std::vector<std::uint8_t> px = frame.draw(*context, lines, clip);
  const std::vector<Segment2> edges = projectedEdges(clip);
  expectLinesOnEdges(px, edges, {0, 255, 0}, 2.5 * std::sqrt(2.0) + 1.0);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const glm::dvec2 mid = (edges[e].a + edges[e].b) * 0.5, along = glm::normalize(edges[e].b - edges[e].a);
    const glm::dvec2 across(-along.y, along.x);
    for (const double side : {-1.5, 1.5}) {
      const glm::dvec2 p = mid + across * side;
      EXPECT_TRUE(lit(px, int(p.x), int(p.y))) << "edge " << e << " is not 5 px wide at its middle";
    }
  }
}

using test_flat::FlatPush;

// A blue wall in front of everything (NDC depth 0.5; the box's depths are above 0.98) over the
// NDC columns x >= -0.2: pixel columns 64 and up (centres at +0.5, the edge at 64.0 on none). The
// box straddles it. Tested mode draws the line pixels left of it only, x-ray all of them over the
// wall, hidden-line all of them, those right of the edge dimmed to round(0.35 * 255) = 89; the
// three share one rasterisation, so hidden-line's and x-ray's line masks are equal.
TEST_F(ColliderLinesTest, BehindAWallTestedHidesXRayShowsAndHiddenLineDimsExactlyTheOccludedPixels) {
  OverlayFrame frame(*context);
  constexpr int kWallColumn = 64;
  const std::vector<glm::vec3> wall{{-0.2f, -1, 0.5f}, {1, -1, 0.5f}, {1, 1, 0.5f},
                                    {-0.2f, -1, 0.5f}, {1, 1, 0.5f},  {-0.2f, 1, 0.5f}};
  const core::Buffer wallBuffer = core::Buffer::withData(
      *context, std::as_bytes(std::span(wall)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, core::MemoryKind::HostVisible);
  gpu::PipelineDesc wallDesc = test_flat::flatPipelineDesc();
  const gpu::Pipeline wallPipeline(*context, frame.first, wallDesc);

  const glm::vec3 eye(3.0f, 2.5f, 5.0f);
  const glm::mat4 clip = viewProj(eye);
  debug::ColliderShow show;
  show.set(0, knownBox());
  show.update();
  debug::ColliderLines lines(*context, frame.overlay, 1);
  lines.upload(show, 0);
  const auto frameIn = [&](debug::DepthMode mode) {
    lines.setDepthMode(mode);
    return frame.draw(*context, lines, clip, [&](VkCommandBuffer cmd) {
      wallPipeline.bind(cmd);
      const VkBuffer vb = wallBuffer.handle();
      const VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
      const FlatPush push{glm::mat4(1.0f), {0.0f, 0.0f, 1.0f, 1.0f}};
      wallPipeline.push(cmd, &push, sizeof push);
      vkCmdDraw(cmd, 6, 1, 0, 0);
    });
  };
  const std::vector<std::uint8_t> tested = frameIn(debug::DepthMode::Tested);
  const std::vector<std::uint8_t> xray = frameIn(debug::DepthMode::XRay);
  const std::vector<std::uint8_t> hidden = frameIn(debug::DepthMode::HiddenLine);
  const std::uint8_t dim = static_cast<std::uint8_t>(std::lround(0.35 * 255));
  int left = 0, right = 0, wrong = 0;
  for (int y = 0; y < int(kH); ++y) {
    for (int x = 0; x < int(kW); ++x) {
      const std::size_t i = (std::size_t(y) * kW + std::size_t(x)) * 4;
      const bool line = xray[i + 1] != 0;  // only lines have green
      const bool behind = x >= kWallColumn;
      if (line) ++(behind ? right : left);
      if ((hidden[i + 1] != 0) != line) ++wrong;  // the same line mask
      if (line && std::abs(int(hidden[i + 1]) - (behind ? dim : 255)) > 1) ++wrong;
      if ((tested[i + 1] != 0) != (line && !behind)) ++wrong;
      if (behind && !line && (tested[i] != 0 || tested[i + 2] != 255)) ++wrong;  // the wall stays
    }
  }
  EXPECT_GT(left, 20) << "the box does not reach the visible side";
  EXPECT_GT(right, 20) << "the box does not reach behind the wall";
  EXPECT_EQ(wrong, 0) << "pixels off the depth modes' expectation";
}

/// Frame `frame`'s buffer bytes of the first `count` vertices.
std::vector<debug::LineVertex> held(const debug::ColliderLines& lines, std::uint32_t frame) {
  const core::Buffer* b = lines.buffer(frame);
  std::vector<debug::LineVertex> out(lines.vertexCount(frame));
  std::memcpy(out.data(), b->mapped(), out.size() * sizeof(debug::LineVertex));
  return out;
}

bool sameAsShow(const std::vector<debug::LineVertex>& held, const debug::ColliderShow& show) {
  return held.size() == show.vertices().size() &&
         std::memcmp(held.data(), show.vertices().data(), show.vertices().size_bytes()) == 0;
}

TEST_F(ColliderLinesTest, EachFrameInFlightReceivesExactlyWhatChangedSinceItWasWritten) {
  OverlayFrame frame(*context);
  debug::ColliderShow show;
  for (std::uint32_t id = 0; id < 4; ++id) {
    show.set(id, Collider::obb(glm::vec3(float(id)), glm::vec3(float(id) + 0.5f)));
  }
  show.update();
  debug::ColliderLines lines(*context, frame.overlay, 2);
  lines.upload(show, 0);
  ASSERT_TRUE(sameAsShow(held(lines, 0), show));

  show.setWorld(1, glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)));
  show.update();
  lines.upload(show, 1);  // frame 1's first upload: all of it
  ASSERT_TRUE(sameAsShow(held(lines, 1), show));

  show.setWorld(3, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2)));
  show.update();
  // Frame 0 missed colliders 1 and 3: a marker written over collider 0's range (which changed in
  // neither) must survive, so nothing but the changes is copied.
  auto* mapped = static_cast<debug::LineVertex*>(lines.buffer(0)->mapped());
  const debug::LineRange untouched = show.range(0);
  mapped[untouched.first].tag = 0xABCDu;
  lines.upload(show, 0);
  std::vector<debug::LineVertex> now = held(lines, 0);
  EXPECT_EQ(now[untouched.first].tag, 0xABCDu) << "an unchanged range was rewritten";
  now[untouched.first].tag = show.vertices()[untouched.first].tag;
  EXPECT_TRUE(sameAsShow(now, show)) << "frame 0 lacks a change it missed";

  show.setVisible(2, false);  // the buffer shrinks
  show.update();
  lines.upload(show, 1);
  EXPECT_TRUE(sameAsShow(held(lines, 1), show));
  EXPECT_EQ(lines.vertexCount(1), 3u * 24u);
}

}  // namespace

// A contact drawn through the Overlay pass (x-ray): the pixels of its witness crosses and normal
// arrow lie on those lines projected from fw::collision::contact's own points, each line's ends
// and middle are lit, and away from where they meet every pixel has its line's colour (witness A
// orange, witness B blue, the normal white).
TEST_F(ColliderLinesTest, AContactsPixelsLieOnItsProjectedWitnessesAndNormalArrow) {
  OverlayFrame frame(*context);
  const glm::mat4 clip = viewProj({2.5f, 1.5f, 3.5f});
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 0.4f, glm::normalize(glm::vec3(1, 2, 3)));
  const collision::Contact c = collision::contact(Collider::obb({-1, -0.5f, -1}, {1, 0.5f, 1}, turn),
                                                  Collider::sphere({0.1f, 0.5f, 0.0f}, 0.8f, turn));
  ASSERT_TRUE(c.overlap);
  ASSERT_GT(c.depth, 0.5);
  const debug::ContactStyle style{0.15, 0.25};
  debug::ColliderShow show;
  show.setContacts(std::span(&c, 1), style);
  show.update();
  debug::ColliderLines lines(*context, frame.overlay, 1);
  lines.setDepthMode(debug::DepthMode::XRay);
  lines.upload(show, 0);
  const std::vector<std::uint8_t> px = frame.draw(*context, lines, clip);

  // The expected lines, from the contact's numbers, each with its colour.
  const debug::Palette palette;
  std::vector<std::pair<Segment2, std::uint32_t>> expected;
  const auto add = [&](const glm::dvec3& p, const glm::dvec3& q, std::uint32_t rgba8) {
    expected.push_back({{project(clip, glm::vec3(p)), project(clip, glm::vec3(q))}, rgba8});
  };
  for (int axis = 0; axis < 3; ++axis) {
    glm::dvec3 arm(0.0);
    arm[axis] = style.crossHalf;
    add(c.pointA - arm, c.pointA + arm, palette.witnessA);
    add(c.pointB - arm, c.pointB + arm, palette.witnessB);
  }
  const glm::dvec3 tip = c.pointB + c.depth * c.normal;
  add(c.pointB, tip, palette.normal);
  for (int k = 0; k < 3; ++k) {  // ends and middle of every line lit
    for (const auto& [s, colour] : expected) {
      const glm::dvec2 p = s.a + (s.b - s.a) * (0.5 * k);
      bool found = false;
      for (int dy = -1; dy <= 1 && !found; ++dy) {
        for (int dx = -1; dx <= 1 && !found; ++dx) found = lit(px, int(p.x) + dx, int(p.y) + dy);
      }
      EXPECT_TRUE(found) << "no lit pixel near (" << p.x << ", " << p.y << ")";
    }
  }
  int litCount = 0, far = 0, wrongColour = 0;
  for (int y = 0; y < int(kH); ++y) {
    for (int x = 0; x < int(kW); ++x) {
      if (!lit(px, x, y)) continue;
      ++litCount;
      // The arrowhead's barbs are within headFraction * depth of the tip: allowed near it.
      const glm::dvec2 centre{x + 0.5, y + 0.5}, tipPx = project(clip, glm::vec3(tip));
      double best = 1e9;
      std::uint32_t nearestColour = 0;
      int near = 0;
      for (const auto& [s, colour] : expected) {
        const double d = distanceToSegment(centre, s);
        near += d <= 2.5;
        if (d < best) {
          best = d;
          nearestColour = colour;
        }
      }
      const bool headRegion =
          glm::length(centre - tipPx) < glm::length(tipPx - project(clip, glm::vec3(c.pointB))) * 0.4;
      if (best > 2.0 && !headRegion) ++far;
      if (near != 1 || headRegion) continue;  // where lines meet, either colour
      const std::size_t i = (std::size_t(y) * kW + std::size_t(x)) * 4;
      const std::uint32_t got = debug::packRgba8(px[i], px[i + 1], px[i + 2]);
      wrongColour += got != nearestColour;
    }
  }
  EXPECT_GT(litCount, 40);
  EXPECT_EQ(far, 0) << "lit pixels farther than 2 px from every projected contact line";
  EXPECT_EQ(wrongColour, 0);
}
