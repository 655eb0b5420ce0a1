// `testbed render --colliders` on scenes/checks/colliders_overlay.json (every shape: rotated obb,
// turned aabb, sphere, capsule, point, a nested bvh; two contacts, one of them a trigger's; a box
// behind an opaque wall), run as a program with the validation layer on (any message is exit 2),
// in every built render mode and depth mode. The line mask is the set of pixels that differ from
// the same frame without colliders. Everything is judged against reference_lines.hpp (the
// collision module's world forms, the analytic shapes, ray tests against the scene's triangles)
// and oracle::cgal, never against the debugger's own vertices.
#include "reference_lines.hpp"

#include "fw/collision/contact.hpp"
#include "fw/debug/contact_lines.hpp"
#include "fw/debug/palette.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/image_file.hpp"
#include "fw/scene/png.hpp"
#include "oracle/cgal/contact.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>

namespace {

using overlay_test::Curve;
using overlay_test::View;

const std::string kScene = std::string(TESTBED_SOURCE_DIR) + "/scenes/checks/colliders_overlay.json";
constexpr std::uint32_t kW = 320, kH = 240;
const char* const kDepthModes[] = {"tested", "xray", "hidden-line"};

/// The frame of `mode` with the wireframes in `depthMode` (empty: without --colliders) and the
/// `extra` flags, rendered once by the real command.
const fw::scene::Image8& frame(const std::string& mode, const std::string& depthMode, const std::string& extra = "") {
  static std::map<std::string, fw::scene::Image8> frames;
  const std::string key = mode + "-" + (depthMode.empty() ? "none" : depthMode) + extra;
  if (const auto it = frames.find(key); it != frames.end()) return it->second;
  std::string name = "overlay-" + key + ".png";
  std::replace(name.begin(), name.end(), ' ', '_');
  const std::filesystem::path out = std::filesystem::path(testing::TempDir()) / name;
  std::string command = std::string(TESTBED_EXE) + " render " + kScene + " --out " + out.string() + " --mode " + mode +
                        " --width " + std::to_string(kW) + " --height " + std::to_string(kH) + " --validation";
  if (!depthMode.empty()) command += " --colliders --depth-mode " + depthMode;
  command += extra;
  EXPECT_EQ(std::system((command + " > /dev/null").c_str()), 0) << command;
  fw::scene::DecodedImage image = fw::scene::decodeImage(out);
  EXPECT_TRUE(image.failure.empty()) << out << ": " << image.failure;
  return frames[key] = std::move(image);
}

/// True where the two frames differ (RGB).
std::vector<char> lineMask(const fw::scene::Image8& with, const fw::scene::Image8& without) {
  std::vector<char> mask(std::size_t(kW) * kH, 0);
  if (with.rgba.size() != mask.size() * 4 || without.rgba.size() != mask.size() * 4) return mask;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    for (int c = 0; c < 3; ++c) mask[i] |= with.rgba[i * 4 + c] != without.rgba[i * 4 + c];
  }
  return mask;
}

/// Writes a mask as a black and white PNG for a person to look at; returns its path.
std::string keepMask(const std::vector<char>& mask, const std::string& name) {
  std::vector<std::uint8_t> rgba(mask.size() * 4, 255);
  for (std::size_t i = 0; i < mask.size(); ++i) rgba[i * 4] = rgba[i * 4 + 1] = rgba[i * 4 + 2] = mask[i] ? 255 : 0;
  const std::filesystem::path dir = std::filesystem::current_path() / "failed-images";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (name + ".png");
  fw::scene::writePng(file, int(kW), int(kH), rgba);
  return file.string();
}

/// The scene, its world after one step, and the reference curves in pixels.
struct Reference {
  fw::scene::Scene scene = fw::scene::loadScene(kScene);
  fw::world::World world{scene};
  View view{scene.camera, kW, kH};
  std::vector<Curve> curves;
  std::vector<std::vector<glm::dvec2>> pixels;  // by curve: its points projected

  Reference() {
    (void)world.step();
    curves = overlay_test::referenceCurves(world, view);
    for (const Curve& c : curves) {
      std::vector<glm::dvec2>& p = pixels.emplace_back();
      for (const glm::dvec3& q : c.points) p.push_back(view.project(q));
    }
  }

  /// The distance from pixel centre `p` to curve `k`.
  [[nodiscard]] double distance(std::size_t k, const glm::dvec2& p) const {
    double best = 1e30;
    for (std::size_t i = 0; i + 1 < pixels[k].size(); ++i) {
      best = std::min(best, overlay_test::distanceToSegment(p, pixels[k][i], pixels[k][i + 1]));
    }
    return best;
  }
  /// The nearest curve to `p` and whether every curve of another collider is more than `clear` px away.
  [[nodiscard]] std::pair<std::size_t, bool> owner(const glm::dvec2& p, double clear) const {
    std::size_t best = 0;
    double bestDistance = 1e30;
    std::vector<double> d(curves.size());
    for (std::size_t k = 0; k < curves.size(); ++k) {
      d[k] = distance(k, p);
      if (d[k] < bestDistance) bestDistance = d[k], best = k;
    }
    for (std::size_t k = 0; k < curves.size(); ++k) {
      if (curves[k].id != curves[best].id && d[k] <= clear) return {best, false};
    }
    return {best, true};
  }
  /// The instances in the step's contacts.
  [[nodiscard]] std::set<std::uint32_t> inContact() const {
    std::set<std::uint32_t> ids;
    for (const fw::world::Contact& c : world.contacts()) ids.insert({c.a, c.b});
    return ids;
  }
};

const Reference& reference() {
  static const Reference r;
  return r;
}

bool lit(const std::vector<char>& mask, int x, int y) {
  return x >= 0 && y >= 0 && x < int(kW) && y < int(kH) && mask[std::size_t(y) * kW + std::size_t(x)] != 0;
}

const std::uint8_t* pixel(const fw::scene::Image8& image, int x, int y) {
  return &image.rgba[(std::size_t(y) * kW + std::size_t(x)) * 4];
}

TEST(OverlayRender, TheStepsContactsAreTheExactOraclesPairs) {
  const Reference& r = reference();
  int inBand = 0;
  const std::set<std::pair<std::uint32_t, std::uint32_t>> oracle = overlay_test::oraclePairs(r.world, inBand);
  std::set<std::pair<std::uint32_t, std::uint32_t>> step;
  for (const fw::world::Contact& c : r.world.contacts()) step.insert({c.a, c.b});
  EXPECT_EQ(step, oracle);
  EXPECT_EQ(inBand, 0) << "pairs in the oracle's band";
  EXPECT_EQ(oracle.size(), 2u) << "the scene has a plain contact and a trigger's";
}

// X-ray draws every line: each box edge's, cross arm's and capsule side line's ends and middle,
// and every 4th point of each circle, have a mask pixel within 1 px; no mask pixel is farther than
// 2 px from every reference curve.
TEST(OverlayRender, XRayLinesLieOnTheProjectedShapesInEveryMode) {
  const Reference& r = reference();
  for (const std::string& mode : fw::render::builtRenderModes()) {
    const std::vector<char> mask = lineMask(frame(mode, "xray"), frame(mode, ""));
    int missing = 0, far = 0, count = 0;
    for (std::size_t k = 0; k < r.curves.size(); ++k) {
      if (!r.curves[k].mustBeLit) continue;
      const auto& p = r.pixels[k];
      std::vector<glm::dvec2> probes;
      if (p.size() == 2) probes = {p[0], (p[0] + p[1]) * 0.5, p[1]};
      for (std::size_t i = 0; p.size() > 2 && i < p.size(); i += 4) probes.push_back(p[i]);
      for (const glm::dvec2& q : probes) {
        bool found = false;
        for (int dy = -1; dy <= 1 && !found; ++dy) {
          for (int dx = -1; dx <= 1 && !found; ++dx) found = lit(mask, int(q.x) + dx, int(q.y) + dy);
        }
        if (!found) ++missing;
      }
    }
    for (int y = 0; y < int(kH); ++y) {
      for (int x = 0; x < int(kW); ++x) {
        if (!lit(mask, x, y)) continue;
        ++count;
        double best = 1e30;
        for (std::size_t k = 0; k < r.curves.size() && best > 2.0; ++k)
          best = std::min(best, r.distance(k, {x + 0.5, y + 0.5}));
        if (best > 2.0) ++far;
      }
    }
    EXPECT_GT(count, 500) << mode;
    EXPECT_EQ(missing, 0) << mode << ": reference points without a line pixel within 1 px; mask "
                          << (missing ? keepMask(mask, "xray-" + mode) : "");
    EXPECT_EQ(far, 0) << mode << ": line pixels farther than 2 px from every reference curve; mask "
                      << (far ? keepMask(mask, "xray-" + mode) : "");
  }
}

// Each line pixel that only one collider's curves reach (others > 3 px away) is pure red when
// the step (= the oracle, above) has that collider in contact, pure green otherwise.
TEST(OverlayRender, RedExactlyOnTheCollidersInContactGreenElsewhere) {
  const Reference& r = reference();
  const std::set<std::uint32_t> contact = r.inContact();
  for (const std::string& mode : fw::render::builtRenderModes()) {
    const fw::scene::Image8& image = frame(mode, "xray");
    const std::vector<char> mask = lineMask(image, frame(mode, ""));
    std::map<std::uint32_t, int> checked;
    int wrong = 0;
    for (int y = 0; y < int(kH); ++y) {
      for (int x = 0; x < int(kW); ++x) {
        if (!lit(mask, x, y)) continue;
        const auto [k, alone] = r.owner({x + 0.5, y + 0.5}, 3.0);
        if (!alone) continue;
        const std::uint32_t id = r.curves[k].id;
        const std::uint8_t* px = pixel(image, x, y);
        const bool red = contact.count(id) != 0;
        if (px[0] != (red ? 255 : 0) || px[1] != (red ? 0 : 255) || px[2] != 0) ++wrong;
        ++checked[id];
      }
    }
    EXPECT_EQ(wrong, 0) << mode;
    for (const fw::world::InstanceId id : r.world.colliders()) {
      EXPECT_GT(checked[id], 10) << mode << ": too few pixels of " << r.world.name(id);
    }
  }
}

// --contact-lines adds, over the wireframes, each step contact's witness crosses and its normal
// arrow (docs/debugger.md, "Contacts"): every added pixel is in the witness or normal colour of the
// palette and lies on the projected arrow of a contact that the exact oracle judges right (its
// shaft from point_b to point_b + depth * normal, crosses and barbs within their reach of its
// ends), and each contact's arrow is drawn along its length.
TEST(OverlayRender, ContactLinesAreTheJudgedContactsArrowsInThePalettesColours) {
  const Reference& r = reference();
  struct Arrow {
    glm::dvec2 tail, tip;
    double reach = 0.0;  // px: the crosses' arms and the barbs around the ends
  };
  std::vector<Arrow> arrows;
  const fw::debug::ContactStyle style;
  for (const fw::world::Contact& c : r.world.contacts()) {
    const fw::collision::Contact k = fw::collision::contact(r.world.placed(c.a), r.world.placed(c.b));
    const oracle::cgal::ContactJudgement j =
        oracle::cgal::judgeContact(r.world.collider(c.a), r.world.collider(c.b), k);
    ASSERT_TRUE(k.overlap && !j.wrong) << r.world.name(c.a) << " - " << r.world.name(c.b);
    const glm::dvec3 tip = k.pointB + k.depth * k.normal;
    const double world = std::max(style.crossHalf, style.headFraction * k.depth * std::sqrt(2.0));
    const double perUnit = r.view.pixelsPerRadian / glm::length(tip - r.view.eye);
    arrows.push_back({r.view.project(k.pointB), r.view.project(tip), 2.0 + 1.5 * world * perUnit});
  }
  ASSERT_EQ(arrows.size(), 2u) << "the scene has two contacts";
  const fw::debug::Palette palette;
  const std::set<std::uint32_t> colours{palette.witnessA, palette.witnessB, palette.normal};
  for (const std::string& mode : {std::string("forward"), std::string("deferred")}) {
    const fw::scene::Image8& image = frame(mode, "xray", " --contact-lines");
    const std::vector<char> mask = lineMask(image, frame(mode, "xray"));
    int off = 0, wrongColour = 0;
    std::vector<int> onShaft(arrows.size(), 0);
    for (int y = 0; y < int(kH); ++y) {
      for (int x = 0; x < int(kW); ++x) {
        if (!lit(mask, x, y)) continue;
        const glm::dvec2 p{x + 0.5, y + 0.5};
        const std::uint8_t* px = pixel(image, x, y);
        wrongColour += colours.count(fw::debug::packRgba8(px[0], px[1], px[2])) == 0;
        bool near = false;
        for (std::size_t k = 0; k < arrows.size(); ++k) {
          const Arrow& a = arrows[k];
          const double shaft = overlay_test::distanceToSegment(p, a.tail, a.tip);
          onShaft[k] += shaft <= 1.0;
          near = near || shaft <= 2.0 || glm::length(p - a.tail) <= a.reach || glm::length(p - a.tip) <= a.reach;
        }
        off += !near;
      }
    }
    EXPECT_EQ(off, 0) << mode << ": pixels away from every contact's arrow; mask "
                      << keepMask(mask, "contacts-" + mode);
    EXPECT_EQ(wrongColour, 0) << mode << ": pixels in none of the witness and normal colours";
    for (std::size_t k = 0; k < arrows.size(); ++k) {
      const double length = glm::length(arrows[k].tip - arrows[k].tail);
      EXPECT_GE(onShaft[k], int(0.8 * length))
          << mode << ": contact " << k << "'s arrow (" << length << " px) is not drawn";
    }
  }
}

// The mask of every deferred mode equals forward's, in every depth mode: the G-buffer depth the
// overlay tests against is forward's depth (the same vertex transform, the same rasteriser).
TEST(OverlayRender, TheLineMaskIsTheSameOverForwardAndEveryDeferredMode) {
  for (const char* depthMode : kDepthModes) {
    const std::vector<char> forward = lineMask(frame("forward", depthMode), frame("forward", ""));
    for (const std::string& mode : fw::render::builtRenderModes()) {
      if (mode == "forward") continue;
      const std::vector<char> mask = lineMask(frame(mode, depthMode), frame(mode, ""));
      int differ = 0;
      for (std::size_t i = 0; i < mask.size(); ++i) differ += mask[i] != forward[i];
      EXPECT_EQ(differ, 0) << mode << " against forward in " << depthMode << "; masks "
                           << (differ ? keepMask(mask, std::string(depthMode) + "-" + mode) + " " +
                                            keepMask(forward, std::string(depthMode) + "-forward")
                                      : "");
    }
  }
}

/// For the box edges: each line pixel that one edge owns, classified by the edge's points within
/// 2 px of it (hidden: behind a triangle of the scene as seen from the eye).
struct EdgeClasses {
  int hidden = 0, visible = 0, wrong = 0;
};

/// `check(px, allHidden)` judges the owned pixels whose nearby edge points are all hidden or all
/// visible (the 1-2 px at the occlusion boundary are left out).
template <class Check>
EdgeClasses classifyEdgePixels(const fw::scene::Image8& image, const std::vector<char>& mask, std::uint32_t onlyId,
                               Check check) {
  const Reference& r = reference();
  const std::vector<overlay_test::Triangle> triangles = overlay_test::sceneTriangles(r.scene);
  EdgeClasses out;
  for (int y = 0; y < int(kH); ++y) {
    for (int x = 0; x < int(kW); ++x) {
      if (!lit(mask, x, y)) continue;
      const glm::dvec2 centre{x + 0.5, y + 0.5};
      const auto [k, alone] = r.owner(centre, 3.0);
      const Curve& c = r.curves[k];
      if (!alone || !c.edge || c.id != onlyId) continue;
      int hiddenNear = 0, near = 0;
      constexpr int kSamples = 400;
      for (int s = 0; s <= kSamples; ++s) {
        const glm::dvec3 p = c.points[0] + (c.points[1] - c.points[0]) * (double(s) / kSamples);
        if (glm::length(r.view.project(p) - centre) > 2.0) continue;
        ++near;
        hiddenNear += overlay_test::hidden(r.view.eye, p, triangles);
      }
      if (near == 0 || (hiddenNear != 0 && hiddenNear != near)) continue;
      const bool allHidden = hiddenNear == near;
      ++(allHidden ? out.hidden : out.visible);
      if (!check(pixel(image, x, y), allHidden)) ++out.wrong;
    }
  }
  return out;
}

// The box behind the wall: hidden-line draws its occluded parts at round(0.35 * 255) = 89 green,
// the rest full green; tested draws only the rest (no mask pixel where every nearby point is hidden).
TEST(OverlayRender, HiddenLineDimsExactlyTheOccludedPartsOfTheBoxBehindTheWall) {
  const Reference& r = reference();
  const std::uint32_t box = *r.world.find("hidden-box");
  for (const std::string& mode : fw::render::builtRenderModes()) {
    const fw::scene::Image8& hiddenLine = frame(mode, "hidden-line");
    const EdgeClasses dim = classifyEdgePixels(
        hiddenLine, lineMask(hiddenLine, frame(mode, "")), box, [](const std::uint8_t* px, bool hidden) {
          return px[0] == 0 && px[2] == 0 && std::abs(int(px[1]) - (hidden ? 89 : 255)) <= 1;
        });
    EXPECT_GT(dim.hidden, 20) << mode << ": the wall hides too little of the box";
    EXPECT_GT(dim.visible, 20) << mode << ": the wall hides too much of the box";
    EXPECT_EQ(dim.wrong, 0) << mode << ": hidden-line pixels of the wrong brightness";
    const fw::scene::Image8& tested = frame(mode, "tested");
    const EdgeClasses shown = classifyEdgePixels(
        tested, lineMask(tested, frame(mode, "")), box,
        [](const std::uint8_t* px, bool hidden) { return !hidden && px[0] == 0 && px[1] == 255 && px[2] == 0; });
    EXPECT_EQ(shown.hidden, 0) << mode << ": tested mode drew hidden parts";
    EXPECT_GT(shown.visible, 20) << mode;
    EXPECT_EQ(shown.wrong, 0) << mode;
  }
}

}  // namespace

namespace {

/// `testbed render` of the test scene at 800x600 in x-ray, with the panel when `panel`.
fw::scene::DecodedImage panelFrame(bool panel) {
  const std::filesystem::path out =
      std::filesystem::path(testing::TempDir()) / (panel ? "overlay-panel.png" : "overlay-nopanel.png");
  std::string command = std::string(TESTBED_EXE) + " render " + kScene + " --out " + out.string() +
                        " --mode deferred --width 800 --height 600 --validation --colliders --depth-mode xray";
  if (panel) command += " --panel";
  EXPECT_EQ(std::system((command + " > /dev/null").c_str()), 0) << command;
  fw::scene::DecodedImage image = fw::scene::decodeImage(out);
  EXPECT_TRUE(image.failure.empty()) << out << ": " << image.failure;
  return image;
}

}  // namespace

// --panel draws Dear ImGui's window over the frame with the wireframes (no validation message):
// what it changes is one filled rectangle from the top-left corner (ImGui's window, its background
// nearly opaque), and the wireframes outside it are the frame without the panel, pixel for pixel.
TEST(OverlayRender, ThePanelIsOneWindowAtTheTopLeftAndLeavesTheRestOfTheFrame) {
  const fw::scene::DecodedImage without = panelFrame(false), with = panelFrame(true);
  ASSERT_EQ(with.rgba.size(), without.rgba.size());
  ASSERT_EQ(with.width, 800u);
  int x0 = 800, y0 = 600, x1 = -1, y1 = -1;
  const auto differs = [&](int x, int y) {
    const std::size_t i = (std::size_t(y) * 800 + std::size_t(x)) * 4;
    return with.rgba[i] != without.rgba[i] || with.rgba[i + 1] != without.rgba[i + 1] ||
           with.rgba[i + 2] != without.rgba[i + 2];
  };
  for (int y = 0; y < 600; ++y) {
    for (int x = 0; x < 800; ++x) {
      if (!differs(x, y)) continue;
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
  }
  ASSERT_GE(x1, 0) << "the panel changed nothing";
  EXPECT_LT(x0, 80);
  EXPECT_LT(y0, 80);
  EXPECT_LT(x1, 799) << "the panel covers the whole width";
  int inside = 0, changed = 0;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x, ++inside) changed += differs(x, y) ? 1 : 0;
  }
  EXPECT_GT(changed, inside * 95 / 100) << "not one filled window: " << changed << " of " << inside;
  // The scene's wireframes still show beside it.
  const fw::scene::DecodedImage bare = [] {
    const std::filesystem::path out = std::filesystem::path(testing::TempDir()) / "overlay-panel-bare.png";
    const std::string command = std::string(TESTBED_EXE) + " render " + kScene + " --out " + out.string() +
                                " --mode deferred --width 800 --height 600 --validation";
    EXPECT_EQ(std::system((command + " > /dev/null").c_str()), 0) << command;
    return fw::scene::decodeImage(out);
  }();
  int linesOutside = 0;
  for (int y = 0; y < 600; ++y) {
    for (int x = 0; x < 800; ++x) {
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1) continue;
      const std::size_t i = (std::size_t(y) * 800 + std::size_t(x)) * 4;
      linesOutside += bare.rgba[i] != with.rgba[i] || bare.rgba[i + 1] != with.rgba[i + 1] ? 1 : 0;
    }
  }
  EXPECT_GT(linesOutside, 200) << "no wireframe left outside the panel";
}
