// The report's render section: `testbed check-render` of every shipped scene (scenes/*.json,
// scenes/checks/*.json) in every built mode and view, in process, on one Vulkan context. The CPU
// reference renders each scene once per lighting input (forward: the exact values; the deferred
// modes: the G-buffer's rounded ones) and every view is read from it; the comparison is
// oracle::cpu_shading::compareImages with the tolerance of docs/rendering.md, as check-render does.
//
// Test-only knob (docs/report.md): TESTBED_REPORT_SKEW_REFERENCE=STEM darkens every instance of the
// scene file STEM.json by half in the reference only, so that its checks must fail.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "oracle/cpu_shading/compare.hpp"
#include "oracle/cpu_shading/reference.hpp"
#include "report_model.hpp"

namespace testbed::report {
namespace {

namespace ref = oracle::cpu_shading;
namespace fs = std::filesystem;

/// The image size of a render check: --width/--height, else 333x217 (check-render-all.sh's: a multiple
/// of 16 neither way), 128x96 with --quick.
glm::uvec2 checkSize(const Settings& settings) {
  const glm::uvec2 fallback = settings.quick ? glm::uvec2(128, 96) : glm::uvec2(333, 217);
  return {settings.width.value_or(fallback.x), settings.height.value_or(fallback.y)};
}

/// The scenes to check: --scene, else every shipped one, sorted.
std::vector<fs::path> sceneFiles(const Settings& settings) {
  std::vector<fs::path> files;
  for (const std::string& s : settings.scenes) files.emplace_back(s);
  if (!files.empty()) return files;
  for (const fs::path& dir : {settings.sourceDir / "scenes", settings.sourceDir / "scenes" / "checks"}) {
    const std::vector<fs::path> here = jsonFilesIn(dir);
    files.insert(files.end(), here.begin(), here.end());
  }
  return files;
}

/// `wanted` if given, else `all`.
std::vector<std::string> subset(const std::vector<std::string>& wanted, const std::vector<std::string>& all) {
  return wanted.empty() ? all : wanted;
}

/// The scene's name in ids: its path below scenes/ without ".json" ("shapes", "checks/grazing").
std::string sceneKey(const fs::path& file, const Settings& settings) {
  const fs::path scenes = fs::weakly_canonical(settings.sourceDir / "scenes");
  const fs::path rel = fs::weakly_canonical(file).lexically_relative(scenes);
  const fs::path key = rel.empty() || rel.native().starts_with("..") ? file.filename() : rel;
  return key.parent_path().empty() ? key.stem().string() : (key.parent_path() / key.stem()).generic_string();
}

/// The reference renders of one scene, per lighting input, made when first needed.
class References {
 public:
  References(const fw::scene::Scene& scene, glm::uvec2 size) : scene_(scene), size_(size) {}
  /// The reference a mode compares with; `snapped`: its alternative interpolation
  /// (ref::Options::snappedInterpolation), which a result failing the first may match instead.
  const ref::ReferenceImage& forMode(const std::string& mode, bool snapped = false) {
    const bool fromGBuffer = mode != "forward";  // the deferred modes light their G-buffer's rounded values
    auto& slot = images_[{fromGBuffer, snapped}];
    if (!slot) {
      ref::Options options;
      options.width = size_.x;
      options.height = size_.y;
      options.fromGBuffer = fromGBuffer;
      options.snappedInterpolation = snapped;
      slot = std::make_unique<ref::ReferenceImage>(ref::renderReference(scene_, options));
    }
    return *slot;
  }

 private:
  const fw::scene::Scene& scene_;
  glm::uvec2 size_;
  std::map<std::pair<bool, bool>, std::unique_ptr<ref::ReferenceImage>> images_;
};

/// The scene the reference renders: `scene`, darkened when the test-only knob names it.
fw::scene::Scene referenceScene(const fw::scene::Scene& scene) {
  fw::scene::Scene out = scene;
  const char* skew = std::getenv("TESTBED_REPORT_SKEW_REFERENCE");
  if (skew != nullptr && scene.file.stem() == skew) {
    for (auto& technique : out.techniques)
      for (auto& instance : technique.instances) instance.color *= 0.5f;
  }
  return out;
}

/// Largest first: how far a comparison is from passing (coverage mismatches weigh most).
double badnessOf(const ref::Comparison& c) {
  return (1.0 - c.withinShare()) + 10.0 * c.mismatchShare() + c.largestDifference / 1000.0;
}

/// The white-where-covered mask of the reference.
fw::scene::Image8 coverageMask(const ref::ReferenceImage& frame) {
  fw::scene::Image8 mask{frame.width, frame.height, std::vector<std::uint8_t>(frame.coverage.size() * 4, 255)};
  for (std::size_t i = 0; i < frame.coverage.size(); ++i)
    for (int c = 0; c < 3; ++c) mask.rgba[i * 4 + c] = frame.coverage[i] ? 255 : 0;
  return mask;
}

/// What one check needs.
struct CheckInput {
  const fw::core::Context* context;
  const fw::scene::Scene* scene;
  std::string key, mode, view, command;
  glm::uvec2 size;
};

/// One check: the GPU frame against the reference, as a card. Passing images are stored halved
/// when larger than 200 pixels across (the page's size budget); failing ones whole.
Card checkOne(const CheckInput& in, References& references) {
  const std::uint32_t before = in.context->validationMessageCount();
  fw::render::RenderedImage gpu = fw::render::renderOffscreen(*in.context, *in.scene, in.size.x, in.size.y,
                                                              fw::render::parseDebugView(in.view), in.mode);
  const std::uint32_t messages = in.context->validationMessageCount() - before;
  const ref::ReferenceImage& frame = references.forMode(in.mode);
  const ref::View view = ref::parseView(in.view);
  fw::scene::Image8 reference = ref::viewImage(frame, view);
  fw::scene::Image8 result{gpu.width, gpu.height, std::move(gpu.rgba)};
  const glm::u8vec3 clear = ref::clearColor8(in.scene->render.clearColor);
  ref::Comparison comparison = ref::compareImages(result, reference, frame.coverage, clear);
  std::optional<fw::scene::Image8> alternative;
  if (!comparison.passes()) {  // the implementation may interpolate from the snapped positions (NVIDIA does)
    alternative = ref::viewImage(references.forMode(in.mode, true), view);
    comparison = ref::compareImages(result, reference, frame.coverage, clear, {}, &*alternative);
  }

  Card card;
  card.id = "render/" + in.key + "/" + in.mode + "/" + in.view;
  card.title = in.key + " · " + in.mode + " · " + in.view;
  card.status = comparison.passes() && messages == 0 ? Status::Pass : Status::Fail;
  card.badness = badnessOf(comparison) + messages;
  card.summary = comparison.summary() + (messages ? ", " + std::to_string(messages) + " validation messages" : "");
  card.command = in.command;
  card.metrics = {{"covered", comparison.covered},
                  {"coverage_mismatches", comparison.coverageMismatches},
                  {"within_share", comparison.withinShare()},
                  {"largest_difference", comparison.largestDifference},
                  {"psnr_db", std::isfinite(comparison.psnr) ? nlohmann::json(comparison.psnr) : nlohmann::json("inf")},
                  {"validation_messages", messages}};
  ImageSet images;
  images.steps = comparison.tolerance.steps;
  images.clear = clear;
  images.heat = ref::heatMap(comparison);
  const bool small = card.status == Status::Pass && in.size.x > 200;
  images.scale = small ? 2 : 1;
  if (small) {
    images.result = downscale(result, 2);
    images.reference = downscale(reference, 2);
    images.heat = downscale(images.heat, 2);
  } else {
    images.coverage = coverageMask(frame);
    images.result = std::move(result);
    images.reference = std::move(reference);
    if (alternative && alternative->rgba != images.reference.rgba) images.alternative = std::move(alternative);
  }
  card.images = std::move(images);
  return card;
}

Section runRender(const Settings& settings, Progress& progress) {
  Section section;
  const glm::uvec2 size = checkSize(settings);
  const std::vector<fs::path> files = sceneFiles(settings);
  const std::vector<std::string> modes = subset(settings.modes, fw::render::builtRenderModes());
  const std::vector<std::string> views = subset(settings.views, fw::scene::viewNames());
  section.note = std::to_string(files.size()) + " scenes × " + std::to_string(modes.size()) + " modes × " +
                 std::to_string(views.size()) + " views at " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                 (settings.quick ? " (--quick: the full matrix at a reduced size; the full report uses 333x217)" : "") +
                 "; tolerance of docs/rendering.md: ≥ 99.5% of covered pixels within 2 steps, ≤ 0.2% coverage "
                 "mismatches";
  fw::core::ContextOptions options;
  options.deviceName = settings.device;
  const fw::core::Context context(options);
  for (const fs::path& file : files) {
    const fw::scene::Scene scene = fw::scene::loadScene(file);
    const fw::scene::Scene skewed = referenceScene(scene);
    References references(skewed, size);
    const std::string key = sceneKey(file, settings);
    for (const std::string& mode : modes) {
      for (const std::string& view : views) {
        const std::string command = settings.testbed.string() + " check-render " + shellQuote(file.string()) +
                                    " --mode " + mode + " --view " + view + " --width " + std::to_string(size.x) +
                                    " --height " + std::to_string(size.y) + " --keep check-render";
        section.cards.push_back(checkOne({&context, &scene, key, mode, view, command, size}, references));
        progress.step("render " + key + " " + mode + " " + view);
      }
    }
  }
  return section;
}

}  // namespace

SectionRunner renderSection() {
  return {"render", "Images: the Vulkan renderers against the CPU reference",
          [](const Settings& s) {
            return sceneFiles(s).size() * subset(s.modes, fw::render::builtRenderModes()).size() *
                   subset(s.views, fw::scene::viewNames()).size();
          },
          &runRender};
}

}  // namespace testbed::report
