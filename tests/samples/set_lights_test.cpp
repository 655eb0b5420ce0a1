// Renderer::setLights, the hook the moving-light samples use: forward takes new lights up to the
// count it was built for and refuses more, naming both counts.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fw/core/offscreen_target.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "vulkan_fixture.hpp"

namespace {

class SetLightsTest : public test_vulkan::ValidatedContextTest {};

TEST_F(SetLightsTest, ForwardRefusesMoreLightsThanItWasBuiltFor) {
  fw::scene::Scene scene = fw::scene::loadScene(std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes/shapes.json");
  const std::size_t built = scene.lights.points.size();
  fw::core::OffscreenTarget target(*context, {16, 16}, 1);
  const fw::render::GpuScene gpuScene(*context, scene);
  const auto renderer = fw::render::makeRenderer("forward", *context, gpuScene, target, {1});
  fw::scene::Lights fewer = scene.lights;
  fewer.points.resize(1);
  EXPECT_NO_THROW(renderer->setLights(fewer));
  fw::scene::Lights more = scene.lights;
  more.points.push_back(more.points.front());
  try {
    renderer->setLights(more);
    FAIL() << "no error";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(built + 1) + " lights, but its light buffers hold " +
                                         std::to_string(built)),
              std::string::npos)
        << e.what();
  }
  const auto deferred = fw::render::makeRenderer("deferred", *context, gpuScene, target, {1});
  EXPECT_NO_THROW(deferred->setLights(more)) << "a deferred mode grows its light buffers";
}

}  // namespace
