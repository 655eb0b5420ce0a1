// Robustness: hundreds of deterministic mutations of each shipped scene either load or fail with a
// SceneError (or fw::Error) that says something; nothing else may escape, crash or hang.
#include <gtest/gtest.h>

#include "fw/scene/scene.hpp"
#include "mutations.hpp"
#include "test_util.hpp"

namespace {

class MutatedScene : public ::testing::TestWithParam<std::string> {};

TEST_P(MutatedScene, LoadsOrFailsWithAMessageNeverAnythingElse) {
  const auto file = scene_test::scenesDir() / (GetParam() + ".json");
  const std::string text = scene_test::readText(file);
  std::uint64_t seed = 1469598103934665603ull;  // FNV-1a of the name: a fixed seed per scene
  for (unsigned char c : GetParam()) seed = (seed ^ c) * 1099511628211ull;
  const auto mutations = scene_test::mutateScene(text, seed, 250);
  std::size_t accepted = 0, rejected = 0;
  for (std::size_t i = 0; i < mutations.size(); ++i) {
    const auto& m = mutations[i];
    try {
      (void)fw::scene::loadSceneFromText(m.text, file);
      ++accepted;
    } catch (const fw::scene::SceneError& e) {
      ++rejected;
      EXPECT_FALSE(e.problems.empty()) << i << " " << m.kind;
      for (const auto& p : e.problems) {
        EXPECT_FALSE(p.empty()) << i << " " << m.kind;
        EXPECT_EQ(p.find("internal error"), std::string::npos) << i << " " << m.kind << ": " << p;
      }
    } catch (const fw::Error& e) {
      ++rejected;
      EXPECT_NE(std::string(e.what()), "") << i << " " << m.kind;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutation " << i << " (" << m.kind << ") threw a non-fw exception: " << e.what();
    } catch (...) {
      ADD_FAILURE() << "mutation " << i << " (" << m.kind << ") threw something that is not an exception";
    }
  }
  // The mutations must reach the validator: most are rejected, some survive (e.g. a deleted optional key).
  EXPECT_GT(rejected, mutations.size() / 2);
  EXPECT_GT(accepted, 0u);
}

INSTANTIATE_TEST_SUITE_P(Scenes, MutatedScene, ::testing::Values("shapes", "colliders", "many_lights"));

}  // namespace
