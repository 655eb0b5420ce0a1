// `testbed view --colliders --dump-contacts` in a real window under a private X server
// (xvfb-run), validation layer on, every built render mode in turn (--mode-every), once with
// resizes: exit 0, no
// validation message, and the JSONL holds one line per step equal to a replay of the World's
// steps on the same scene (frame, begin / stay / end with names and pair ids, state hash), its
// contacts the exact oracle's pairs.
#include "reference_lines.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace {

const std::string kScene = std::string(TESTBED_SOURCE_DIR) + "/scenes/checks/colliders_overlay.json";

/// Runs `command`, returning its exit status and what it printed (stdout and stderr).
std::pair<int, std::string> run(const std::string& command) {
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), int(buffer.size()), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

/// The 16 hexadecimal digits of a 64-bit id, as docs/formats.md writes them.
std::string hex64(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

/// Expects one JSON event array to be the step's contacts.
void expectEvents(const nlohmann::json& events, std::span<const fw::world::Contact> contacts,
                  const fw::world::World& world, const std::string& where) {
  ASSERT_TRUE(events.is_array()) << where;
  ASSERT_EQ(events.size(), contacts.size()) << where;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    EXPECT_EQ(events[i].at("pair").get<std::string>(), hex64(contacts[i].id)) << where;
    EXPECT_EQ(events[i].at("a").get<std::string>(), world.name(contacts[i].a)) << where;
    EXPECT_EQ(events[i].at("b").get<std::string>(), world.name(contacts[i].b)) << where;
    EXPECT_EQ(events[i].at("trigger").get<bool>(), contacts[i].trigger) << where;
  }
}

void viewAndReplay(const std::string& depthMode, const std::string& extra = {}) {
  constexpr int kFrames = 12;
  const std::filesystem::path log =
      std::filesystem::path(testing::TempDir()) / ("view-contacts-" + depthMode + ".jsonl");
  std::filesystem::remove(log);
  const std::string command = std::string(XVFB_RUN) + " -a -s \"-screen 0 1280x1024x24 -noreset\" " + TESTBED_EXE +
                              " view " + kScene + " --frames " + std::to_string(kFrames) +
                              " --validation --width 320 --height 240 --mode forward --mode-every 2 --colliders" +
                              " --depth-mode " + depthMode + " --dump-contacts " + log.string() + extra;
  const auto [status, output] = run(command);
  ASSERT_EQ(status, 0) << command << "\n" << output;
  EXPECT_EQ(output.find("[vulkan "), std::string::npos) << output;
  EXPECT_NE(output.find(" 0 validation message(s)"), std::string::npos) << output;
  EXPECT_NE(
      output.find("modes shown: forward deferred deferred-subpass deferred-volumes deferred-tiled deferred-clustered"),
      std::string::npos)
      << output;

  const fw::scene::Scene scene = fw::scene::loadScene(kScene);
  fw::world::World world(scene);
  std::ifstream in(log);
  ASSERT_TRUE(in) << log;
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    const fw::world::StepResult step = world.step();
    ++lines;
    const std::string where = "line " + std::to_string(lines);
    EXPECT_EQ(j.at("frame").get<std::uint64_t>(), world.frame()) << where;
    expectEvents(j.at("begin"), step.begin, world, where + " begin");
    expectEvents(j.at("stay"), step.stay, world, where + " stay");
    expectEvents(j.at("end"), step.end, world, where + " end");
    EXPECT_EQ(j.at("hash").get<std::string>(), hex64(world.stateHash())) << where;
  }
  EXPECT_GE(lines, kFrames) << "one line per step, a step per frame";
  int inBand = 0;
  std::set<std::pair<std::uint32_t, std::uint32_t>> contacts;
  for (const fw::world::Contact& c : world.contacts()) contacts.insert({c.a, c.b});
  EXPECT_EQ(contacts, overlay_test::oraclePairs(world, inBand));
  EXPECT_FALSE(contacts.empty());
}

TEST(OverlayView, XvfbEveryModeTestedWithoutValidationMessagesAndTheContactsOfEveryStep) { viewAndReplay("tested"); }

// Resized every 3 frames too: the overlay's framebuffers follow the new images and depth.
TEST(OverlayView, XvfbEveryModeHiddenLineResizedWithoutValidationMessagesAndTheContactsOfEveryStep) {
  viewAndReplay("hidden-line", " --resize-every 3");
}

// The debugger's panel shown too (Dear ImGui's GLFW and Vulkan backends in the window, its pass
// timers per frame slot), every mode in turn and resized: still no validation message.
TEST(OverlayView, XvfbEveryModeWithThePanelResizedWithoutValidationMessagesAndTheContactsOfEveryStep) {
  viewAndReplay("xray", " --panel --resize-every 4");
}

}  // namespace
