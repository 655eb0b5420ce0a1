// The report's debugger section: the collider wireframes (fw::debug::Debugger, `testbed render
// --colliders`) over every built render mode, for each scene with colliders (scenes/*.json,
// scenes/checks/*.json and the samples' examples/<name>/scene.json). Per scene, one check:
//  - the world's step (fw::world) finds exactly the pairs the exact oracle (oracle::cgal) says
//    collide, among the pairs with a mover (pairs in the oracle's band are counted, not judged);
//  - the wireframes are drawn (the frame with them differs from the frame without) and their line
//    mask (the pixels that differ) is the same over forward and over every deferred mode, as the
//    G-buffer's depth is forward's (docs/debugger.md).
// The card's picture is forward's frame with the wireframes in x-ray: red on the colliders in
// contact, green elsewhere.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "colliders.hpp"
#include "fw/core/context.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "fw/world/world.hpp"
#include "oracle/cgal/live_check.hpp"
#include "report_model.hpp"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;

/// The size of the debugger's frames (the full report's is larger).
VkExtent2D frameSize(const Settings& settings) { return settings.quick ? VkExtent2D{240, 180} : VkExtent2D{480, 360}; }

/// The scenes with at least one collider, sorted: the shipped ones and the samples'.
std::vector<fs::path> colliderScenes(const Settings& settings) {
  std::vector<fs::path> files;
  const auto add = [&](const fs::path& file) {
    try {
      const fw::scene::Scene scene = fw::scene::loadScene(file);
      if (fw::world::World(scene).colliderCount() > 0) files.push_back(file);
    } catch (const fw::Error&) {
      // a scene that does not load is the render section's failure, not this one's
    }
  };
  for (const fs::path& dir : {settings.sourceDir / "scenes", settings.sourceDir / "scenes" / "checks"}) {
    if (!fs::is_directory(dir)) continue;
    for (const fs::path& f : jsonFilesIn(dir)) add(f);
  }
  const fs::path examples = settings.sourceDir / "examples";
  if (fs::is_directory(examples)) {
    std::vector<fs::path> here;
    for (const auto& entry : fs::directory_iterator(examples))
      if (fs::is_regular_file(entry.path() / "scene.json")) here.push_back(entry.path() / "scene.json");
    std::sort(here.begin(), here.end());
    for (const fs::path& f : here) add(f);
  }
  return files;
}

/// The pairs with a mover that the exact oracle says collide; `inBand` counts those in its band.
std::set<std::pair<std::uint32_t, std::uint32_t>> oraclePairs(const fw::world::World& world, int& inBand) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const oracle::cgal::JudgedPair& p : oracle::cgal::judgeMoverPairs(world)) {
    if (p.verdict.inBand) {
      ++inBand;
      continue;
    }
    if (p.verdict.collides) out.insert({std::min(p.a, p.b), std::max(p.a, p.b)});
  }
  return out;
}

/// True where the two frames differ (RGB).
std::vector<char> lineMask(const fw::scene::Image8& with, const fw::scene::Image8& without) {
  std::vector<char> mask(std::size_t(with.width) * with.height, 0);
  if (with.rgba.size() != without.rgba.size() || with.rgba.size() != mask.size() * 4) return mask;
  for (std::size_t i = 0; i < mask.size(); ++i)
    for (int c = 0; c < 3; ++c) mask[i] |= with.rgba[i * 4 + c] != without.rgba[i * 4 + c];
  return mask;
}

/// The name of `file` in ids: below the source tree, without ".json" ("checks/colliders_overlay").
std::string sceneKey(const fs::path& file, const Settings& settings) {
  std::string key = fs::relative(file, settings.sourceDir).replace_extension().generic_string();
  if (key.rfind("scenes/", 0) == 0) key = key.substr(7);
  return key;
}

Card checkScene(const fw::core::Context& context, const fs::path& file, const Settings& settings, Progress& progress) {
  const fw::scene::Scene scene = fw::scene::loadScene(file);
  const VkExtent2D size = frameSize(settings);
  Card card;
  card.id = "debugger/" + sceneKey(file, settings);
  card.title = sceneKey(file, settings) + ": wireframes in every mode, contacts against the exact oracle";
  card.command = shellQuote(settings.testbed.string()) + " render " + shellQuote(file.string()) +
                 " --colliders --depth-mode xray --out colliders.png --width " + std::to_string(size.width) +
                 " --height " + std::to_string(size.height);

  fw::world::World world(scene);
  (void)world.step();
  std::set<std::pair<std::uint32_t, std::uint32_t>> found;
  for (const fw::world::Contact& c : world.contacts()) found.insert({std::min(c.a, c.b), std::max(c.a, c.b)});
  int inBand = 0;
  const auto expected = oraclePairs(world, inBand);

  const ColliderArgs colliders{.colliders = true, .depthMode = "xray"};
  std::vector<char> forwardMask;
  std::size_t modesDiffering = 0, lit = 0;
  const std::uint32_t messagesBefore = context.validationMessageCount();
  for (const std::string& mode : fw::render::builtRenderModes()) {
    const FrameSettings frame{mode, "composite", size.width, size.height};
    fw::render::RenderedImage with = renderWithColliders(context, scene, frame, colliders);
    const fw::render::RenderedImage without =
        fw::render::renderOffscreen(context, scene, size.width, size.height, fw::render::DebugView::Composite, mode);
    const std::vector<char> mask = lineMask(with, without);
    if (mode == "forward") {
      forwardMask = mask;
      lit = static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1));
      card.picture = fw::scene::Image8{with.width, with.height, std::move(with.rgba)};
      card.pictureCaption = "forward with the wireframes (x-ray): red in contact, green free";
    } else if (mask != forwardMask) {
      ++modesDiffering;
    }
    progress.step("debugger " + sceneKey(file, settings) + " " + mode, 2);
  }

  const bool contactsRight = found == expected;
  const std::uint32_t messages = context.validationMessageCount() - messagesBefore;
  card.status = contactsRight && modesDiffering == 0 && lit > 0 && messages == 0 ? Status::Pass : Status::Fail;
  card.badness = static_cast<double>(modesDiffering) + (contactsRight ? 0.0 : 10.0);
  card.summary = std::to_string(world.colliderCount()) + " colliders, " + std::to_string(found.size()) +
                 " contacts (the oracle: " + std::to_string(expected.size()) + ", " + std::to_string(inBand) +
                 " in its band); " + std::to_string(lit) + " line pixels over forward, " +
                 std::to_string(modesDiffering) + " deferred modes with another line mask" +
                 (messages ? ", " + std::to_string(messages) + " validation messages" : "");
  card.facts = {{"colliders", std::to_string(world.colliderCount())},
                {"contacts (step)", std::to_string(found.size())},
                {"contacts (oracle)", std::to_string(expected.size())},
                {"pairs in band", std::to_string(inBand)},
                {"line pixels", std::to_string(lit)},
                {"modes with another mask", std::to_string(modesDiffering)}};
  card.metrics = {{"colliders", world.colliderCount()},
                  {"contacts", found.size()},
                  {"oracle_contacts", expected.size()},
                  {"in_band", inBand},
                  {"line_pixels", lit},
                  {"modes_differing", modesDiffering}};
  return card;
}

Section runDebugger(const Settings& settings, Progress& progress) {
  Section section;
  const std::vector<fs::path> files = colliderScenes(settings);
  const VkExtent2D size = frameSize(settings);
  section.note = std::to_string(files.size()) + " scenes with colliders, each in " +
                 std::to_string(fw::render::builtRenderModes().size()) + " modes at " + std::to_string(size.width) +
                 "x" + std::to_string(size.height) + " with and without the wireframes (x-ray)";
  std::optional<fw::core::Context> context;  // one for the section (see renderWithColliders)
  for (const fs::path& file : files) {
    try {
      if (!context) {
        fw::core::ContextOptions options;
        options.deviceName = settings.device;
        context.emplace(options);
      }
      section.cards.push_back(checkScene(*context, file, settings, progress));
    } catch (const fw::Error& e) {
      Card card;
      card.id = "debugger/" + sceneKey(file, settings);
      card.title = sceneKey(file, settings);
      card.status = Status::Fail;
      card.summary = e.what();
      section.cards.push_back(std::move(card));
    }
  }
  return section;
}

}  // namespace

SectionRunner debuggerSection() {
  return {"debugger", "Debugger: the collider wireframes over every mode, the step against the exact oracle",
          [](const Settings& s) { return colliderScenes(s).size() * 2 * fw::render::builtRenderModes().size(); },
          &runDebugger};
}

}  // namespace testbed::report
