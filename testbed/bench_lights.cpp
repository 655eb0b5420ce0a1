// `testbed bench-lights [--modes M,...] [--counts 1,4,...] [--sizes WxH,...] [--sweeps ...] [--out DIR]`:
// the lighting cost against the number of point lights, for every built render mode and a bare
// compute kernel (issue 9, point 3; DESIGN.md's command table). Timings only: nothing here is a
// pass/fail check except the kernel's sums against the CPU reference (exit 1 when they differ).
//
// The scene (built here, seeded): a floor under a grid of the shapes of scenes/assets, seen from
// above at an angle so that every pixel is covered, and N point lights drawn uniformly in the box
// over the visible floor (the "scene volume", y in [0.1, 3] m). Three sweeps:
//   fixed-radius      every light has --radius: lights get denser as N grows;
//   fixed-coverage    the radius shrinks with N so that about --coverage lights reach a covered pixel:
//                     r = cbrt(3 K V / (4 pi N)) for density N / V, then calibrated on the measured
//                     count (r *= cbrt(K / measured), a few rounds; capped at the box's diagonal). The
//                     lights fill the whole slab, so the proxies' total cross-section N pi r^2 grows as
//                     N^(1/3) while the light-pixels stay fixed;
//   surface-coverage  the same target, but each light's height over the floor shrinks with the radius
//                     (y = 0.1 + u min(r, 2.9), u drawn once per light in [0, 1]): the lights stay
//                     within reach of the floor, N pi r^2 stays about constant (r *= sqrt(K / measured)).
//                     Against fixed-coverage it tells a cost that follows the rasterised area of light
//                     volumes from one that follows their number or size (bench/README.md).
// Every row reports the MEASURED average number of lights whose sphere holds a covered pixel's world
// position (the G-buffer's, from the CPU reference's rasteriser: d < R, where lighting.glsl's window
// is non-zero), over every covered pixel or an even subsample of them (at most 1e8 light tests).
//
// Timing: core::PassTimer (Vulkan timestamps) around renderer->record(), one submitted frame at a
// time; after --warmup frames the median of --min-frames frames, or of --slow-frames frames when a
// warm-up frame took over --slow-frame-ms (one over 10x that is kept as the first of them); no point
// runs more than --max-seconds once it has --slow-frames frames (the row says how many). The "shading" time of a row is its total minus its
// "gbuffer" pass (forward, deferred-subpass: the whole frame); ns per light-pixel divides it by
// covered pixels x measured lights per pixel, ns per pixel-light by W x H x N (= ms per light per
// megapixel), vs_kernel by the kernel's shading time at the same point.
//
// The kernel ("kernel" rows, shaders/bench/shade_kernel.comp): the G-buffer of the same frame (the
// CPU reference's, the values the GPU's RGBA16F/RGBA8 G-buffer stores) in storage buffers, every
// light on every covered pixel with lighting.glsl's pointLightContribution, the sums written back.
// Points up to --check-budget light-pixels compare those sums with the CPU reference's linear colour.
//
// Output in --out DIR: lights.csv, lights.json, lights.md (tables), one gnuplot script and PNG per
// sweep x size (shading ms against light count, log-log, one line per mode) when gnuplot is on the
// PATH. --append keeps an earlier run's rows of points this run does not measure (modes merged
// later, a sweep run apart), so one folder can collect a sweep made in several runs.
#include <vulkan/vulkan.h>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "options.hpp"
#include "fw/cases/cases.hpp"
#include "fw/core/barrier.hpp"
#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/core/pass_timer.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/shader_dir.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace {

namespace fs = std::filesystem;
namespace ref = oracle::cpu_shading;
using Clock = std::chrono::steady_clock;

constexpr const char* kKernel = "kernel";
constexpr double kMaxLightTests = 1e8;  // light tests per lights-per-pixel measurement
constexpr std::uint32_t kMaxLights = 1u << 20;

/// The command line of `testbed bench-lights`.
struct BenchLightsArgs {
  std::string modes;  // empty: every built mode + kernel
  std::string counts = "1,4,16,64,256,1024,4096";
  std::string sizes = "1280x720,1920x1080";
  std::optional<std::uint32_t> width, height;
  std::string sweeps = "fixed-radius,fixed-coverage";
  std::string out = "out/bench-lights";
  testbed::DeviceArgs device;  // --device, --validation
  std::string assets = std::string(TESTBED_SOURCE_DIR) + "/scenes/assets";
  bool quick = false;
  bool append = false;
  std::uint32_t warmup = 1, minFrames = 50, slowFrames = 3;
  double slowFrameMs = 500.0, maxSeconds = 60.0;
  double radius = 2.0, coverage = 8.0;
  double checkBudget = 2e8;
  std::uint64_t seed = 1;
};

struct Size {
  std::uint32_t width = 0, height = 0;
  bool operator==(const Size&) const = default;
};

/// The comma-separated items of `text` (option `option`, for messages); none empty.
std::vector<std::string> splitList(const std::string& text, const std::string& option) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (items.back().empty()) throw testbed::UsageError(option + " '" + text + "': an empty item (expected a comma-separated list)");
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

/// A whole number in [lo, hi] from `text`, or UsageError naming `option`.
std::uint32_t parseNumber(const std::string& text, const std::string& option, std::uint32_t lo, std::uint32_t hi) {
  std::size_t used = 0;
  unsigned long value = 0;
  try {
    value = std::stoul(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || text[0] == '-' || value < lo || value > hi) {
    throw testbed::UsageError(option + ": '" + text + "' is not a whole number in " + std::to_string(lo) + ".." +
                              std::to_string(hi));
  }
  return static_cast<std::uint32_t>(value);
}

std::vector<std::uint32_t> parseCounts(const std::string& text) {
  std::vector<std::uint32_t> counts;
  for (const std::string& item : splitList(text, "--counts")) counts.push_back(parseNumber(item, "--counts", 1, kMaxLights));
  return counts;
}

std::vector<Size> parseSizes(const std::string& text) {
  std::vector<Size> sizes;
  for (const std::string& item : splitList(text, "--sizes")) {
    const std::size_t x = item.find('x');
    if (x == std::string::npos) throw testbed::UsageError("--sizes: '" + item + "' is not WIDTHxHEIGHT (e.g. 1280x720)");
    sizes.push_back({parseNumber(item.substr(0, x), "--sizes width", 1, 16384),
                     parseNumber(item.substr(x + 1), "--sizes height", 1, 16384)});
  }
  return sizes;
}

std::vector<std::string> parseChoices(const std::string& text, const std::string& option,
                                      const std::vector<std::string>& allowed) {
  std::vector<std::string> items = splitList(text, option);
  for (const std::string& item : items) {
    if (std::find(allowed.begin(), allowed.end(), item) == allowed.end()) {
      std::string names;
      for (const std::string& a : allowed) names += (names.empty() ? "" : ", ") + a;
      throw testbed::UsageError(option + ": '" + item + "' is not one of " + names);
    }
  }
  return items;
}

// ---- the scene ----

/// The box the lights are drawn in: the visible floor's bounds, y in [0.1, 3].
struct LightBox {
  glm::vec3 lo{0.0f}, hi{0.0f};
  [[nodiscard]] double volume() const { return double(hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z); }
  [[nodiscard]] double diagonal() const { return glm::length(glm::dvec3(hi - lo)); }
};

/// The camera of the benchmark scene and the bounds (x, z) of the floor it sees at `aspect`: the
/// four corner rays of the view frustum meet the plane y = 0.
LightBox visibleFloor(const fw::scene::Camera& camera, double aspect) {
  const glm::dvec3 eye(camera.position);
  const fw::scene::CameraBasis basis = camera.basis();
  const glm::dvec3 &f = basis.forward, &s = basis.right, &u = basis.up;
  const double ty = std::tan(glm::radians(double(camera.fovYDegrees)) / 2.0), tx = ty * aspect;
  LightBox box{glm::vec3(1e30f), glm::vec3(-1e30f)};
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const glm::dvec3 d = f + s * (sx * tx) + u * (sy * ty);
      if (d.y >= -1e-3) throw fw::Error("bench-lights: the benchmark camera sees above the horizon");
      const glm::dvec3 hit = eye + d * (-eye.y / d.y);
      box.lo = glm::min(box.lo, glm::vec3(hit));
      box.hi = glm::max(box.hi, glm::vec3(hit));
    }
  }
  box.lo.y = 0.1f;
  box.hi.y = 3.0f;
  return box;
}

/// The benchmark scene for image aspect `aspect` (no lights yet), loaded through the scene loader
/// (the models and texture from `assets`), and the light box over its visible floor.
std::pair<fw::scene::Scene, LightBox> benchScene(double aspect, std::uint64_t seed, const fs::path& assets) {
  using nlohmann::json;
  fw::scene::Camera camera;
  camera.position = {0.0f, 16.0f, 10.0f};
  camera.target = {0.0f, 0.0f, -2.0f};
  camera.fovYDegrees = 60.0f;
  camera.nearPlane = 0.5f;
  camera.farPlane = 100.0f;
  const LightBox box = visibleFloor(camera, aspect);

  const std::array<const char*, 5> shapes{"cube", "sphere", "torus", "cylinder", "cone"};
  json models = json::array({{{"id", "floor"}, {"VD", "VDmesh"}, {"model", "plane.obj"}, {"format", "OBJ"}}});
  for (const char* shape : shapes) {
    models.push_back({{"id", shape}, {"VD", "VDmesh"}, {"model", std::string(shape) + ".obj"}, {"format", "OBJ"}});
  }
  const glm::vec3 centre = (box.lo + box.hi) * 0.5f, half = (box.hi - box.lo) * 0.5f;
  json elements = json::array({{{"id", "floor"}, {"model", "floor"}, {"texture", {"palette"}},
                                {"translate", {centre.x, 0.0f, centre.z}}, {"scale", {half.x + 1.0f, 1.0f, half.z + 1.0f}},
                                {"color", {0.6, 0.6, 0.6}}, {"specular", 0.2}, {"shininess", 16}}});
  // A grid of shapes, 3 m apart, over the visible floor; each turned and tinted at random.
  fw::cases::RandomSource draw(seed);
  int index = 0;
  for (float z = box.lo.z + 1.5f; z < box.hi.z - 1.0f; z += 3.0f) {
    for (float x = box.lo.x + 1.5f; x < box.hi.x - 1.0f; x += 3.0f, ++index) {
      elements.push_back({{"id", "shape" + std::to_string(index)},
                          {"model", shapes[static_cast<std::size_t>(index) % shapes.size()]},
                          {"texture", {"palette"}},
                          {"translate", {x, 0.8f, z}},
                          {"eulerAngles", {0.0, draw.uniform(0.0, 360.0), 0.0}},
                          {"scale", {0.8, 0.8, 0.8}},
                          {"color", {draw.uniform(0.4, 1.0), draw.uniform(0.4, 1.0), draw.uniform(0.4, 1.0)}},
                          {"specular", draw.uniform(0.1, 0.8)},
                          {"shininess", draw.uniform(8.0, 64.0)}});
    }
  }
  const json doc = {
      {"models", models},
      {"textures", json::array({{{"id", "palette"}, {"texture", "palette.png"}, {"format", "C"}}})},
      {"instances", json::array({{{"technique", "Lit"}, {"elements", elements}}})},
  };
  fw::scene::Scene scene =
      fw::scene::loadSceneFromText(doc.dump(), assets / "bench_lights.json");  // paths resolve in `assets`
  scene.camera = camera;  // the box above was made for this camera
  scene.lights.ambient = glm::vec3(0.02f);
  scene.lights.points.clear();
  return {std::move(scene), box};
}

/// `count` lights drawn uniformly in `box` (seeded), each of radius `radius`.
std::vector<fw::scene::PointLight> drawLights(const LightBox& box, std::uint32_t count, std::uint64_t seed) {
  fw::cases::RandomSource draw(seed);
  std::vector<fw::scene::PointLight> lights(count);
  for (fw::scene::PointLight& light : lights) {
    light.position = {draw.uniform(box.lo.x, box.hi.x), draw.uniform(box.lo.y, box.hi.y), draw.uniform(box.lo.z, box.hi.z)};
    light.color = {draw.uniform(0.5, 1.0), draw.uniform(0.5, 1.0), draw.uniform(0.5, 1.0)};
    light.intensity = 1.0f;
  }
  return lights;
}

/// The covered pixels of a G-buffer.
struct Coverage {
  std::vector<std::uint32_t> covered;  ///< indices of covered pixels
};

/// The mean number of `lights` (of radius `radius`) whose sphere holds a covered pixel's stored world
/// position, over every covered pixel or an even subsample (at most kMaxLightTests light tests).
double lightsPerPixel(const ref::GBuffer& gbuffer, const Coverage& coverage,
                      const std::vector<fw::scene::PointLight>& lights, double radius) {
  const std::size_t n = coverage.covered.size();
  if (n == 0 || lights.empty()) return 0.0;
  const double tests = double(n) * double(lights.size());
  const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(tests / kMaxLightTests)));
  const float r2 = static_cast<float>(radius * radius);
  std::uint64_t hits = 0, samples = 0;
  for (std::size_t k = 0; k < n; k += stride, ++samples) {
    const glm::vec3 x(gbuffer.position[coverage.covered[k]]);
    for (const fw::scene::PointLight& light : lights) {
      const glm::vec3 d = light.position - x;
      hits += glm::dot(d, d) < r2 ? 1u : 0u;
    }
  }
  return double(hits) / double(samples);
}

// ---- the bare kernel ----

/// shaders/bench/shade_kernel.comp over one G-buffer: storage buffers, one compute pipeline.
class ShadeKernel {
 public:
  /// Uploads `gbuffer` (unpacked to vec4s) for a camera at `eye` and ambient colour `ambient`.
  ShadeKernel(const fw::core::Context& context, const ref::GBuffer& gbuffer, glm::vec3 eye, glm::vec3 ambient)
      : context_(context),
        width_(gbuffer.width),
        height_(gbuffer.height),
        layout_(context, kernelBindings()),
        set_(context, layout_, 1),
        sums_(context, VkDeviceSize(gbuffer.width) * gbuffer.height * sizeof(glm::vec4),
              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, fw::core::MemoryKind::DeviceLocal) {
    push_.cameraPosition = glm::vec4(eye, 1.0f);
    push_.ambient = glm::vec4(ambient, 0.0f);
    push_.width = width_;
    push_.height = height_;
    std::vector<glm::vec4> albedo(gbuffer.albedo.size());
    for (std::size_t i = 0; i < albedo.size(); ++i) {
      const auto& a = gbuffer.albedo[i];
      albedo[i] = glm::vec4(a[0], a[1], a[2], a[3]) / 255.0f;  // what an RGBA8 UNORM texel reads as
    }
    for (const std::span<const glm::vec4> data : {std::span<const glm::vec4>(gbuffer.position),
                                                  std::span<const glm::vec4>(gbuffer.normal),
                                                  std::span<const glm::vec4>(albedo)}) {
      inputs_.push_back(fw::core::Buffer::withData(context, std::as_bytes(data), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                   fw::core::MemoryKind::DeviceLocal));
      set_.setBuffer(static_cast<std::uint32_t>(inputs_.size() - 1), inputs_.back().handle());
    }
    set_.setBuffer(kSums, sums_.handle());
    makePipeline();
  }

  /// Replaces the lights (a new buffer, the descriptor re-pointed).
  void setLights(const std::vector<fw::scene::PointLight>& lights) {
    // std430 Lights of shade_kernel.comp: a 16-byte header (count + padding), then 32 bytes per light.
    std::vector<glm::vec4> packed(1 + 2 * lights.size(), glm::vec4(0.0f));
    const std::uint32_t count = static_cast<std::uint32_t>(lights.size());
    std::memcpy(&packed[0], &count, sizeof count);
    for (std::size_t i = 0; i < lights.size(); ++i) {
      packed[1 + 2 * i] = glm::vec4(lights[i].position, lights[i].radius);
      packed[2 + 2 * i] = glm::vec4(lights[i].color, lights[i].intensity);
    }
    lights_ = std::make_unique<fw::core::Buffer>(fw::core::Buffer::withData(
        context_, std::as_bytes(std::span<const glm::vec4>(packed)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
        fw::core::MemoryKind::DeviceLocal));
    set_.setBuffer(kLights, lights_->handle());
  }

  /// Records the dispatch, ending pass "lighting" on `timer`.
  void record(VkCommandBuffer cmd, fw::core::PassTimer& timer) const {
    // Note: an execution dependency from everything before (the timer's first timestamp) to the
    // dispatch. lavapipe runs a dispatch at once but resolves timestamps with its rasteriser's
    // work, so without it both timestamps land after the dispatch (0.13 ms seen for a 180 ms one).
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr,
                         0, nullptr, 0, nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
    const VkDescriptorSet set = set_.handle(0);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_.get(), 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push_, &push_);
    vkCmdDispatch(cmd, (width_ + 7) / 8, (height_ + 7) / 8, 1);
    // The sums are for a later download (transfer).
    fw::core::memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                            VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
    timer.mark(cmd, "lighting");
  }

  /// The last dispatch's per-pixel sums (rgb; background 0).
  [[nodiscard]] std::vector<glm::vec4> sums() const {
    const std::vector<std::byte> bytes = sums_.download();
    std::vector<glm::vec4> out(bytes.size() / sizeof(glm::vec4));
    std::memcpy(out.data(), bytes.data(), out.size() * sizeof(glm::vec4));
    return out;
  }

 private:
  static constexpr std::uint32_t kLights = 3, kSums = 4;
  struct Push {  // mirrors Push in shade_kernel.comp
    glm::vec4 cameraPosition;
    glm::vec4 ambient;
    std::uint32_t width, height;
  };

  static std::vector<fw::gpu::DescriptorBinding> kernelBindings() {
    std::vector<fw::gpu::DescriptorBinding> bindings;
    for (std::uint32_t b = 0; b <= kSums; ++b) {
      bindings.push_back({b, fw::gpu::DescriptorKind::StorageBuffer, VK_SHADER_STAGE_COMPUTE_BIT, 0});
    }
    return bindings;
  }

  void makePipeline() {
    const VkDevice device = context_.device();
    const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(Push)};
    const VkDescriptorSetLayout setLayout = layout_.handle();
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    fw::core::check(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout), "vkCreatePipelineLayout (shade kernel)");
    pipelineLayout_ = {device, layout, vkDestroyPipelineLayout};

    const std::vector<std::uint32_t> code = fw::gpu::readSpirv(fw::gpu::shaderPath("bench/shade_kernel.comp"));
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = code.size() * sizeof(std::uint32_t);
    moduleInfo.pCode = code.data();
    VkShaderModule module = VK_NULL_HANDLE;
    fw::core::check(vkCreateShaderModule(device, &moduleInfo, nullptr, &module), "vkCreateShaderModule (shade kernel)");
    const fw::core::DeviceHandle<VkShaderModule> shader(device, module, vkDestroyShaderModule);

    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = shader.get();
    info.stage.pName = "main";
    info.layout = pipelineLayout_.get();
    VkPipeline pipeline = VK_NULL_HANDLE;
    fw::core::check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
                    "vkCreateComputePipelines (shade kernel)");
    pipeline_ = {device, pipeline, vkDestroyPipeline};
  }

  const fw::core::Context& context_;
  std::uint32_t width_, height_;
  fw::gpu::DescriptorSetLayout layout_;
  fw::gpu::DescriptorSet set_;
  std::vector<fw::core::Buffer> inputs_;  // position, normal, albedo
  fw::core::Buffer sums_;
  std::unique_ptr<fw::core::Buffer> lights_;
  fw::core::DeviceHandle<VkPipelineLayout> pipelineLayout_;
  fw::core::DeviceHandle<VkPipeline> pipeline_;
  Push push_{};
};

// ---- timing ----

/// The medians of one point.
struct Timing {
  std::vector<std::pair<std::string, double>> passes;  ///< per-pass medians (ms), in mark order
  double totalMs = 0.0;                                 ///< median of the per-frame sums
  double wallMs = 0.0;                                  ///< median wall-clock time of submit-to-finish (a sanity check)
  std::uint32_t frames = 0;                             ///< frames the medians are over
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// Runs `frame` (one submitted, finished, timed frame) by the policy of the header comment.
/// A warm-up frame over kKeepWarmup x --slow-frame-ms is kept as the first timed frame: at that
/// length what a first frame pays extra (caches, lazy allocations) is noise, and lavapipe's slowest
/// points take minutes per frame.
constexpr double kKeepWarmup = 10.0;

Timing timeFrames(const BenchLightsArgs& args, const std::function<std::vector<fw::core::PassTime>()>& frame) {
  std::vector<std::vector<fw::core::PassTime>> frames;
  std::vector<double> walls;
  const auto timed = [&] {
    const Clock::time_point t0 = Clock::now();
    frames.push_back(frame());
    walls.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    double sum = 0.0;
    for (const fw::core::PassTime& t : frames.back()) sum += t.milliseconds;
    return sum;
  };
  double slowest = 0.0;
  for (std::uint32_t i = 0; i < args.warmup; ++i) {
    slowest = std::max(slowest, timed());
    if (slowest <= kKeepWarmup * args.slowFrameMs) frames.clear(), walls.clear();
  }
  const std::uint32_t wanted = slowest > args.slowFrameMs ? args.slowFrames : args.minFrames;
  const Clock::time_point start = Clock::now();
  while (frames.size() < wanted) {
    (void)timed();
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (frames.size() >= args.slowFrames && seconds > args.maxSeconds) break;
  }
  Timing timing;
  timing.frames = static_cast<std::uint32_t>(frames.size());
  std::vector<double> totals;
  for (const auto& passes : frames) {
    double sum = 0.0;
    for (const fw::core::PassTime& t : passes) sum += t.milliseconds;
    totals.push_back(sum);
  }
  timing.totalMs = median(totals);
  timing.wallMs = median(walls);
  for (std::size_t p = 0; p < frames.front().size(); ++p) {
    std::vector<double> values;
    for (const auto& passes : frames) values.push_back(passes.at(p).milliseconds);
    timing.passes.emplace_back(frames.front()[p].pass, median(values));
  }
  return timing;
}

// ---- rows and output ----

struct Row {
  std::string device, mode, sweep;
  Size size;
  std::uint32_t lights = 0;
  double radius = 0.0, lightsPerPixel = 0.0;
  std::size_t covered = 0;
  Timing timing;
  std::optional<double> kernelMaxError;  // kernel rows checked against the reference

  [[nodiscard]] std::optional<double> pass(const std::string& name) const {
    for (const auto& [pass, ms] : timing.passes) {
      if (pass == name) return ms;
    }
    return std::nullopt;
  }
  /// Total minus the G-buffer pass: the cost of lighting (the whole frame where there is no G-buffer pass).
  [[nodiscard]] double shadingMs() const { return timing.totalMs - pass("gbuffer").value_or(0.0); }
  [[nodiscard]] double nsPerLightPixel() const {
    const double lightPixels = double(covered) * lightsPerPixel;
    return lightPixels > 0.0 ? shadingMs() * 1e6 / lightPixels : 0.0;
  }
  [[nodiscard]] double nsPerPixelLight() const {
    return shadingMs() * 1e6 / (double(size.width) * size.height * lights);
  }
};

std::string number(double v, int digits = 6) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

std::string sizeName(Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

/// The kernel row at the same point as `row`, if one ran.
const Row* kernelRow(const std::vector<Row>& rows, const Row& row) {
  for (const Row& k : rows) {
    if (k.mode == kKernel && k.sweep == row.sweep && k.size == row.size && k.lights == row.lights) {
      return &k;
    }
  }
  return nullptr;
}

void writeCsv(const fs::path& file, const std::vector<Row>& rows) {
  std::ofstream out(file);
  out << "device,mode,sweep,width,height,lights,radius,avg_lights_per_pixel,covered_pixels,frames,gbuffer_ms,"
         "lighting_ms,total_ms,shading_ms,ns_per_light_pixel,ns_per_pixel_light,vs_kernel,wall_ms,passes\n";
  for (const Row& r : rows) {
    const Row* k = kernelRow(rows, r);
    std::string passes;
    for (const auto& [name, ms] : r.timing.passes) passes += (passes.empty() ? "" : " ") + name + "=" + number(ms);
    const auto opt = [](std::optional<double> v) { return v ? number(*v) : std::string(); };
    out << '"' << r.device << "\"," << r.mode << ',' << r.sweep << ',' << r.size.width << ',' << r.size.height << ','
        << r.lights << ',' << number(r.radius) << ',' << number(r.lightsPerPixel) << ',' << r.covered << ','
        << r.timing.frames << ',' << opt(r.pass("gbuffer")) << ',' << opt(r.pass("lighting")) << ','
        << number(r.timing.totalMs) << ',' << number(r.shadingMs()) << ',' << number(r.nsPerLightPixel()) << ','
        << number(r.nsPerPixelLight()) << ','
        << (k != nullptr && k->shadingMs() > 0.0 ? number(r.shadingMs() / k->shadingMs(), 4) : std::string()) << ','
        << number(r.timing.wallMs) << ',' << passes << '\n';
  }
  if (!out) throw fw::Error("bench-lights: could not write " + file.string());
}

/// The rows of an earlier lights.csv (for --append); throws fw::Error naming the file and line on a
/// row it cannot read.
std::vector<Row> readCsv(const fs::path& file) {
  std::vector<Row> rows;
  std::ifstream in(file);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (number == 1) continue;  // the header
    const auto bad = [&] { return fw::Error(file.string() + ":" + std::to_string(number) + ": not a bench-lights row"); };
    Row r;
    const std::size_t close = line.find("\",", 1);
    if (line.empty() || line[0] != '"' || close == std::string::npos) throw bad();
    r.device = line.substr(1, close - 1);
    std::vector<std::string> f;
    std::size_t start = close + 2;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1) {
      f.push_back(line.substr(start, comma - start));
    }
    f.push_back(line.substr(start));
    if (f.size() != 18) throw bad();
    try {
      r.mode = f[0];
      r.sweep = f[1];
      r.size = {static_cast<std::uint32_t>(std::stoul(f[2])), static_cast<std::uint32_t>(std::stoul(f[3]))};
      r.lights = static_cast<std::uint32_t>(std::stoul(f[4]));
      r.radius = std::stod(f[5]);
      r.lightsPerPixel = std::stod(f[6]);
      r.covered = std::stoul(f[7]);
      r.timing.frames = static_cast<std::uint32_t>(std::stoul(f[8]));
      r.timing.totalMs = std::stod(f[11]);
      r.timing.wallMs = std::stod(f[16]);
      std::istringstream passes(f[17]);  // "name=ms name=ms ..."
      for (std::string pass; passes >> pass;) {
        const std::size_t eq = pass.find('=');
        if (eq == std::string::npos) throw bad();
        r.timing.passes.emplace_back(pass.substr(0, eq), std::stod(pass.substr(eq + 1)));
      }
    } catch (const std::logic_error&) {
      throw bad();
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

/// Adds `value` to `list` unless it is there (first-seen order).
template <typename T>
void addOnce(std::vector<T>& list, const T& value) {
  if (std::find(list.begin(), list.end(), value) == list.end()) list.push_back(value);
}

/// The same point (mode, sweep, size, light count).
bool samePoint(const Row& a, const Row& b) {
  return a.mode == b.mode && a.sweep == b.sweep && a.size == b.size && a.lights == b.lights;
}

void writeJson(const fs::path& file, const std::vector<Row>& rows, const nlohmann::json& settings) {
  nlohmann::json doc = {{"settings", settings}, {"rows", nlohmann::json::array()}};
  for (const Row& r : rows) {
    nlohmann::json passes = nlohmann::json::object();
    for (const auto& [name, ms] : r.timing.passes) passes[name] = ms;
    nlohmann::json row = {{"device", r.device}, {"mode", r.mode}, {"sweep", r.sweep}, {"width", r.size.width},
                          {"height", r.size.height}, {"lights", r.lights}, {"radius", r.radius},
                          {"avg_lights_per_pixel", r.lightsPerPixel}, {"covered_pixels", r.covered},
                          {"frames", r.timing.frames}, {"passes_ms", passes}, {"total_ms", r.timing.totalMs},
                          {"wall_ms", r.timing.wallMs},
                          {"shading_ms", r.shadingMs()}, {"ns_per_light_pixel", r.nsPerLightPixel()},
                          {"ns_per_pixel_light", r.nsPerPixelLight()}};
    if (const Row* k = kernelRow(rows, r); k != nullptr && k->shadingMs() > 0.0) row["vs_kernel"] = r.shadingMs() / k->shadingMs();
    if (r.kernelMaxError) row["kernel_max_error"] = *r.kernelMaxError;
    doc["rows"].push_back(row);
  }
  std::ofstream(file) << doc.dump(1) << '\n';
}

/// lights.md: per sweep x size, the shading ms of every mode against the light count (with the
/// measured coverage and each mode's ratio to the kernel), then ns per light-pixel.
void writeMarkdown(const fs::path& file, const std::vector<Row>& rows, const std::vector<std::string>& modes,
                   const std::vector<std::string>& sweeps, const std::vector<Size>& sizes) {
  std::ofstream out(file);
  const auto find = [&](const std::string& mode, const std::string& sweep, Size size, std::uint32_t lights) -> const Row* {
    for (const Row& r : rows) {
      if (r.mode == mode && r.sweep == sweep && r.size == size && r.lights == lights) return &r;
    }
    return nullptr;
  };
  for (const std::string& sweep : sweeps) {
    for (const Size size : sizes) {
      std::vector<std::uint32_t> counts;
      std::string device;
      for (const Row& r : rows) {
        if (r.sweep == sweep && r.size == size) addOnce(counts, r.lights), device = r.device;
      }
      if (counts.empty()) continue;
      std::sort(counts.begin(), counts.end());
      out << "#### " << sweep << ", " << sizeName(size) << ", " << device << "\n";
      for (const bool nanoseconds : {false, true}) {
        out << (nanoseconds ? "\nns per light-pixel: per light reaching a pixel (lighting ms / (covered pixels × "
                              "lights/px)) / per pixel × light (lighting ms / (W × H × lights), = ms per light per megapixel):"
                            : "\nLighting ms (frame minus G-buffer pass; median), in parentheses ÷ kernel at the same point:")
            << "\n\n| lights | radius (m) | lights/px |";
        for (const std::string& mode : modes) out << ' ' << mode << " |";
        out << "\n| ---: | ---: | ---: |";
        for (std::size_t m = 0; m < modes.size(); ++m) out << " ---: |";
        out << '\n';
        for (const std::uint32_t n : counts) {
          const Row* any = nullptr;
          std::string cells;
          for (const std::string& mode : modes) {
            const Row* r = find(mode, sweep, size, n);
            if (r == nullptr) {
              cells += " |";
              continue;
            }
            any = r;
            const Row* k = kernelRow(rows, *r);
            if (nanoseconds) {
              cells += ' ' + (r->lightsPerPixel > 0.0 ? number(r->nsPerLightPixel(), 3) : std::string("–")) + " / " +
                       number(r->nsPerPixelLight(), 3);
            } else {
              cells += ' ' + number(r->shadingMs(), 4);
            }
            if (!nanoseconds && k != nullptr && k != r && k->shadingMs() > 0.0) cells += " (" + number(r->shadingMs() / k->shadingMs(), 3) + ")";
            cells += " |";
          }
          out << "| " << n << " | " << number(any->radius, 3) << " | " << number(any->lightsPerPixel, 3) << " |" << cells << '\n';
        }
      }
      out << '\n';
    }
  }
}

/// One gnuplot script (and data file) per sweep x size; runs gnuplot when it is on the PATH.
/// Returns the PNGs written.
std::vector<fs::path> writePlots(const fs::path& dir, const std::vector<Row>& rows, const std::vector<std::string>& modes,
                                 const std::vector<std::string>& sweeps, const std::vector<Size>& sizes) {
  const bool haveGnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  std::vector<fs::path> pngs;
  for (const std::string& sweep : sweeps) {
    for (const Size size : sizes) {
      const std::string stem = "lights-" + sweep + "-" + sizeName(size);
      std::ofstream data(dir / (stem + ".dat"));
      std::string plot;
      int block = 0;
      std::string device;
      for (const std::string& mode : modes) {
        data << "# " << mode << "\n";
        for (const Row& r : rows) {
          if (r.mode != mode || r.sweep != sweep || !(r.size == size)) continue;
          data << r.lights << ' ' << number(r.shadingMs()) << ' ' << number(r.lightsPerPixel) << '\n';
          device = r.device;
        }
        data << "\n\n";
        plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + "'" + stem + ".dat' index " +
                std::to_string(block++) + " using 1:2 with linespoints title '" + mode + "'";
      }
      data.close();
      std::ofstream gp(dir / (stem + ".gp"));
      gp << "set terminal pngcairo size 900,600 noenhanced\nset output '" << stem << ".png'\n"
         << "set title 'lighting cost, " << sweep << ", " << sizeName(size) << ", " << device << "'\n"
         << "set logscale xy\nset xlabel 'lights'\nset ylabel 'lighting ms (frame minus G-buffer pass), median'\n"
         << "set key top left\nset grid\n"
         << plot << '\n';
      gp.close();
      if (haveGnuplot) {
        const std::string command = "cd '" + dir.string() + "' && gnuplot '" + stem + ".gp'";
        if (std::system(command.c_str()) != 0) throw fw::Error("bench-lights: gnuplot failed on " + (dir / (stem + ".gp")).string());
        pngs.push_back(dir / (stem + ".png"));
      }
    }
  }
  if (!haveGnuplot) std::fprintf(stderr, "bench-lights: gnuplot not found: wrote the .gp scripts, no PNGs\n");
  return pngs;
}

// ---- the run ----

/// The radius of `sweep` for `count` lights: fixed, or calibrated to about args.coverage lights per
/// pixel. For surface-coverage it also sets the lights' heights for that radius (from the heights
/// drawLights gave them, read as fractions of the box's height).
double sweepRadius(const BenchLightsArgs& args, const std::string& sweep, const LightBox& box,
                   std::vector<fw::scene::PointLight>& lights, const ref::GBuffer& gbuffer, const Coverage& coverage) {
  if (sweep == "fixed-radius") return args.radius;
  const bool surface = sweep == "surface-coverage";
  const float height = box.hi.y - box.lo.y;
  std::vector<float> fractions;  // surface-coverage: u per light, y = lo.y + u * min(r, height)
  if (surface) {
    for (const fw::scene::PointLight& light : lights) fractions.push_back((light.position.y - box.lo.y) / height);
  }
  const auto place = [&](double r) {
    if (!surface) return;
    const float top = std::min(static_cast<float>(r), height);
    for (std::size_t i = 0; i < lights.size(); ++i) lights[i].position.y = box.lo.y + fractions[i] * top;
  };
  const double target = std::min(args.coverage, double(lights.size()));
  double r = std::cbrt(3.0 * target * box.volume() / (4.0 * std::numbers::pi * double(lights.size())));
  for (int round = 0; round < (surface ? 8 : 4); ++round) {
    r = std::min(r, box.diagonal());
    place(r);
    const double measured = lightsPerPixel(gbuffer, coverage, lights, r);
    if (measured <= 0.0) {
      r *= 2.0;
    } else {
      r *= surface ? std::sqrt(target / measured) : std::cbrt(target / measured);
    }
  }
  r = std::min(r, box.diagonal());
  place(r);
  return r;
}

int runBenchLights(BenchLightsArgs args) {
  if (args.quick) {
    args.counts = "1,16";
    args.sizes = "64x48";
    args.sweeps = "fixed-radius,fixed-coverage,surface-coverage";
    args.minFrames = args.slowFrames = 3;
  }
  const std::vector<std::uint32_t> counts = parseCounts(args.counts);
  std::vector<Size> sizes = parseSizes(args.sizes);
  if (args.width || args.height) {
    if (!args.width || !args.height) throw testbed::UsageError("--width and --height go together (or use --sizes)");
    sizes = {{*args.width, *args.height}};
  }
  const std::vector<std::string> sweeps = parseChoices(args.sweeps, "--sweeps", {"fixed-radius", "fixed-coverage", "surface-coverage"});
  std::vector<std::string> allModes = fw::render::builtRenderModes();
  allModes.emplace_back(kKernel);
  const std::vector<std::string> modes = args.modes.empty() ? allModes : parseChoices(args.modes, "--modes", allModes);
  if (args.slowFrames == 0 || args.minFrames < args.slowFrames) {
    throw testbed::UsageError("--slow-frames must be at least 1 and at most --min-frames");
  }
  const fs::path outDir = args.out;
  std::vector<Row> earlier;  // --append: an earlier run's rows, less the points this run measures again
  if (args.append && fs::exists(outDir / "lights.csv")) earlier = readCsv(outDir / "lights.csv");
  fs::create_directories(outDir);

  fw::core::ContextOptions options;
  options.applicationName = "testbed bench-lights";
  options.deviceName = args.device.device;
  options.validation = args.device.validation;
  fw::core::Context context(options);
  fw::core::PassTimer timer(context);
  const std::string device = context.deviceName();
  std::fprintf(stderr, "bench-lights: device %s\n", device.c_str());

  std::vector<Row> rows;
  const auto allRows = [&] {
    std::vector<Row> all;
    for (const Row& old : earlier) {
      if (std::none_of(rows.begin(), rows.end(), [&](const Row& r) { return samePoint(r, old); })) all.push_back(old);
    }
    all.insert(all.end(), rows.begin(), rows.end());
    return all;
  };
  bool kernelOk = true;
  const Clock::time_point start = Clock::now();
  for (const Size size : sizes) {
    auto [scene, box] = benchScene(double(size.width) / size.height, args.seed, args.assets);
    // The G-buffer of this view (the lights do not change it): the CPU reference's, as the GPU stores it.
    ref::Options refOptions;
    refOptions.width = size.width;
    refOptions.height = size.height;
    refOptions.fromGBuffer = true;
    refOptions.lighting = false;
    const ref::ReferenceImage frame = ref::renderReference(scene, refOptions);
    Coverage coverage;
    for (std::uint32_t i = 0; i < frame.gbuffer.position.size(); ++i) {
      if (frame.gbuffer.position[i].w != 0.0f) coverage.covered.push_back(i);
    }
    std::fprintf(stderr, "bench-lights: %s: %zu of %u pixels covered, light box %.1f x %.1f x %.1f m\n",
                 sizeName(size).c_str(), coverage.covered.size(), size.width * size.height, box.hi.x - box.lo.x,
                 box.hi.y - box.lo.y, box.hi.z - box.lo.z);
    std::unique_ptr<ShadeKernel> kernel;
    if (std::find(modes.begin(), modes.end(), kKernel) != modes.end()) {
      kernel = std::make_unique<ShadeKernel>(context, frame.gbuffer, scene.camera.position, scene.lights.ambient);
    }
    for (const std::string& sweep : sweeps) {
      for (const std::uint32_t count : counts) {
        std::vector<fw::scene::PointLight> lights = drawLights(box, count, args.seed + count);
        const double radius = sweepRadius(args, sweep, box, lights, frame.gbuffer, coverage);
        for (fw::scene::PointLight& light : lights) light.radius = static_cast<float>(radius);
        const double perPixel = lightsPerPixel(frame.gbuffer, coverage, lights, radius);
        scene.lights.points = lights;
        for (const std::string& mode : modes) {
          Row row{device, mode, sweep, size, count, radius, perPixel, coverage.covered.size(), {}, {}};
          if (mode == kKernel) {
            kernel->setLights(lights);
            row.timing = timeFrames(args, [&] {
              context.submitImmediate([&](VkCommandBuffer cmd) {
                timer.begin(cmd);
                kernel->record(cmd, timer);
              });
              return timer.read();
            });
            if (double(coverage.covered.size()) * count <= args.checkBudget) {
              // The kernel's sums against the CPU reference lighting the same G-buffer in double.
              ref::Options lit = refOptions;
              lit.lighting = true;
              const ref::ReferenceImage expected = ref::renderReference(scene, lit);
              const std::vector<glm::vec4> sums = kernel->sums();
              double worst = 0.0;
              for (const std::uint32_t i : coverage.covered) {
                const glm::dvec3 e = expected.linear[i];
                const double d = glm::length(glm::dvec3(glm::vec3(sums[i])) - e) / std::max(1.0, glm::length(e));
                worst = std::max(worst, d);
              }
              row.kernelMaxError = worst;
              if (worst > 1e-4 * (1.0 + std::sqrt(double(count)))) {
                std::fprintf(stderr, "bench-lights: the kernel's sums differ from the CPU reference by %.3g (relative)\n", worst);
                kernelOk = false;
              }
            }
          } else {
            const fw::render::GpuScene gpuScene(context, scene);
            fw::core::OffscreenTarget target(context, VkExtent2D{size.width, size.height}, 1, VK_FORMAT_R8G8B8A8_UNORM);
            const std::unique_ptr<fw::render::Renderer> renderer =
                fw::render::makeRenderer(mode, context, gpuScene, target, {1, fw::render::DebugView::Composite});
            renderer->setPassTimer(&timer);
            renderer->update(0, scene.camera);
            row.timing = timeFrames(args, [&] {
              context.submitImmediate([&](VkCommandBuffer cmd) {
                timer.begin(cmd);
                renderer->record(cmd, 0, 0);
              });
              return timer.read();
            });
            context.waitIdle();
          }
          std::string passes;
          for (const auto& [name, ms] : row.timing.passes) passes += " " + name + " " + number(ms, 4) + " ms";
          std::fprintf(stderr, "bench-lights [%5.0f s] %-16s %-14s %s N=%-6u r=%-7.3g %6.3g lights/px: %u frames,%s\n",
                       std::chrono::duration<double>(Clock::now() - start).count(), mode.c_str(), sweep.c_str(),
                       sizeName(size).c_str(), count, radius, perPixel, row.timing.frames, passes.c_str());
          rows.push_back(std::move(row));
        }
        // Written after every point, so a run cut short keeps what it measured.
        writeCsv(outDir / "lights.csv", allRows());
      }
    }
  }
  const nlohmann::json settings = {{"device", device}, {"counts", args.counts}, {"sweeps", args.sweeps},
                                   {"radius", args.radius}, {"coverage", args.coverage}, {"seed", args.seed},
                                   {"warmup", args.warmup}, {"min_frames", args.minFrames},
                                   {"slow_frames", args.slowFrames}, {"slow_frame_ms", args.slowFrameMs},
                                   {"max_seconds", args.maxSeconds}};
  const std::vector<Row> all = allRows();
  writeJson(outDir / "lights.json", all, settings);
  std::vector<std::string> plotModes, plotSweeps;
  std::vector<Size> plotSizes;
  for (const Row& r : all) {
    addOnce(plotModes, r.mode);
    addOnce(plotSweeps, r.sweep);
    addOnce(plotSizes, r.size);
  }
  const std::vector<fs::path> pngs = writePlots(outDir, all, plotModes, plotSweeps, plotSizes);
  writeMarkdown(outDir / "lights.md", all, plotModes, plotSweeps, plotSizes);
  std::printf("device: %s\nwrote lights.csv, lights.json, lights.md and %zu plot(s) in %s\n", device.c_str(), pngs.size(),
              outDir.string().c_str());
  context.waitIdle();
  if (context.validationMessageCount() > 0) {
    throw fw::Error("the validation layer reported " + std::to_string(context.validationMessageCount()) +
                    " message(s) (printed above)");
  }
  return kernelOk ? testbed::kExitOk : testbed::kExitCheckFailed;
}

}  // namespace

void testbed::addBenchLightsCommand(CLI::App& program, int& exitStatus) {
  auto args = std::make_shared<BenchLightsArgs>();
  CLI::App* cmd = addCommand(program, CommandText{"bench-lights", "lighting cost against light count per render mode (CSV, JSON, PNG plots)",
      "[--modes M,...] [--counts 1,4,...] [--sizes WxH,...] [--sweeps ...] [--out DIR] [options]",
      R"(Times every built render mode (and a bare compute kernel running lighting.glsl's formula over
the same frame's G-buffer) on a seeded scene with N random point lights, with Vulkan timestamp
queries: the median of --min-frames frames, or of --slow-frames when a frame takes over
--slow-frame-ms. Sweeps: fixed-radius (--radius), fixed-coverage (the radius shrinks with N
so that about --coverage lights reach a pixel) and surface-coverage (the same, with the lights'
heights shrinking with the radius). Every row reports the measured average lights
per covered pixel. Writes lights.csv, lights.json and one gnuplot PNG per sweep x size into
--out; progress on stderr. Exit 0, 1 if the kernel's sums differ from the CPU reference, 2 on
bad input.)"});
  const std::string modes = [] {
    std::string list;
    for (const std::string& m : fw::render::builtRenderModes()) list += m + ",";
    return list + kKernel;
  }();
  cmd->add_option("--modes,--variants", args->modes, "comma-separated modes (default: all of " + modes + ")")
      ->type_name("M,...");
  cmd->add_option("--counts", args->counts, "comma-separated light counts, 1.." + std::to_string(kMaxLights))
      ->type_name("N,...")
      ->capture_default_str();
  cmd->add_option("--sizes", args->sizes, "comma-separated image sizes")->type_name("WxH,...")->capture_default_str();
  cmd->add_option("--width", args->width, "one image size instead of --sizes (with --height)")
      ->type_name("W")
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--height", args->height, "one image size instead of --sizes (with --width)")
      ->type_name("H")
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--sweeps", args->sweeps, "fixed-radius, fixed-coverage and/or surface-coverage")->type_name("S,...")->capture_default_str();
  cmd->add_option("--out", args->out, "results folder")->type_name("DIR")->capture_default_str();
  cmd->add_option("--radius", args->radius, "the light radius of the fixed-radius sweep (m)")
      ->type_name("R")
      ->check(CLI::Range(0.01, 1000.0))
      ->capture_default_str();
  cmd->add_option("--coverage", args->coverage, "lights per covered pixel aimed at by the coverage sweeps")
      ->type_name("K")
      ->check(CLI::Range(0.01, 100000.0))
      ->capture_default_str();
  cmd->add_option("--warmup", args->warmup, "untimed frames before each point")->check(CLI::Range(0, 100))->capture_default_str();
  cmd->add_option("--min-frames", args->minFrames, "frames per point")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--slow-frames", args->slowFrames, "frames per point when a warm-up frame is slow")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--slow-frame-ms", args->slowFrameMs, "a warm-up frame over this is slow")
      ->check(CLI::Range(0.0, 1e7))
      ->capture_default_str();
  cmd->add_option("--max-seconds", args->maxSeconds, "stop a point after this once it has --slow-frames frames")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--check-budget", args->checkBudget,
                  "check the kernel's sums against the CPU reference up to this many light-pixels per point")
      ->check(CLI::Range(0.0, 1e12))
      ->capture_default_str();
  cmd->add_option("--assets", args->assets, "the folder of the scene's meshes and texture (plane.obj, cube.obj, ..., palette.png)")
      ->type_name("DIR")
      ->capture_default_str();
  addSeedOption(*cmd, args->seed, "seeds the scene's shapes and the lights");
  cmd->add_flag("--append", args->append,
                "keep the rows of DIR/lights.csv that this run does not measure (e.g. modes built later) and plot them all");
  cmd->add_flag("--quick", args->quick, "the smoke test: 64x48, counts 1,16, every sweep, 3 frames (numbers mean nothing)");
  addDeviceOptions(*cmd, args->device, "fails the command");
  cmd->callback([args, &exitStatus] { exitStatus = runBenchLights(*args); });
}
