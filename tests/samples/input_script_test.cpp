// fw::core::InputScript (docs/formats.md "Input script"): the replay semantics against what a
// window's events do (Window::onKey: a press is an edge and holds the key down until its release),
// and every malformed line named by file, line and field.
#include <gtest/gtest.h>

#include <string>

#include "fw/base/error.hpp"
#include "fw/core/input_script.hpp"

namespace {

using fw::core::InputScript;
using fw::core::InputState;

std::string errorOf(const std::string& text) {
  try {
    (void)InputScript::parse(text, "script.jsonl");
  } catch (const fw::Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(InputScript, PressHoldsTheKeyUntilReleaseAndIsAnEdgeOnce) {
  const InputScript script = InputScript::parse(
      "{\"frame\": 2, \"key\": \"W\", \"action\": \"press\"}\n"
      "{\"frame\": 5, \"key\": \"W\", \"action\": \"release\"}\n",
      "s");
  InputState state;
  for (std::uint64_t frame = 0; frame < 8; ++frame) {
    script.apply(frame, state);
    EXPECT_EQ(state.keyDown(GLFW_KEY_W), frame >= 2 && frame < 5) << "frame " << frame;
    EXPECT_EQ(state.keyPressed(GLFW_KEY_W), frame == 2) << "frame " << frame;
  }
}

TEST(InputScript, TapIsPressedForOneFrameAndNeverHeld) {
  const InputScript script = InputScript::parse("{\"frame\": 3, \"key\": \"7\", \"action\": \"tap\"}", "s");
  InputState state;
  for (std::uint64_t frame = 0; frame < 6; ++frame) {
    script.apply(frame, state);
    EXPECT_EQ(state.keyPressed(GLFW_KEY_7), frame == 3);
    EXPECT_FALSE(state.keyDown(GLFW_KEY_7));
  }
}

TEST(InputScript, MouseButtonsAndScrollFollowTheirFrames) {
  const InputScript script = InputScript::parse(
      "\n{\"frame\": 1, \"mouse\": [10, 20]}\n"
      "{\"frame\": 1, \"button\": \"left\", \"action\": \"press\"}\n"
      "{\"frame\": 4, \"mouse\": [13.5, 16]}\n"
      "{\"frame\": 4, \"scroll\": -2}\n"
      "{\"frame\": 6, \"button\": \"left\", \"action\": \"release\"}\n",
      "s");
  InputState state;
  script.apply(0, state);
  EXPECT_EQ(state.cursor(), glm::dvec2(0.0));
  script.apply(1, state);
  EXPECT_EQ(state.cursor(), glm::dvec2(10.0, 20.0));
  EXPECT_TRUE(state.mouseDown(GLFW_MOUSE_BUTTON_LEFT));
  script.apply(2, state);
  EXPECT_EQ(state.cursorDelta(), glm::dvec2(0.0)) << "no move in frame 2";
  script.apply(3, state);
  script.apply(4, state);
  EXPECT_EQ(state.cursorDelta(), glm::dvec2(3.5, -4.0));
  EXPECT_EQ(state.scroll(), -2.0);
  script.apply(5, state);
  EXPECT_EQ(state.scroll(), 0.0) << "scroll belongs to its frame only";
  EXPECT_TRUE(state.mouseDown(GLFW_MOUSE_BUTTON_LEFT));
  script.apply(6, state);
  EXPECT_FALSE(state.mouseDown(GLFW_MOUSE_BUTTON_LEFT));
  EXPECT_EQ(script.lastFrame(), 6u);
}

TEST(InputScript, EventsOutOfOrderAreSortedByFrameKeepingFileOrderWithin) {
  const InputScript script = InputScript::parse(
      "{\"frame\": 9, \"key\": \"A\", \"action\": \"press\"}\n"
      "{\"frame\": 1, \"key\": \"B\", \"action\": \"press\"}\n"
      "{\"frame\": 1, \"key\": \"B\", \"action\": \"release\"}\n",
      "s");
  ASSERT_EQ(script.events().size(), 3u);
  EXPECT_EQ(script.events()[0].line, 2u);
  EXPECT_EQ(script.events()[1].line, 3u);
  EXPECT_EQ(script.events()[2].line, 1u);
  InputState state;
  script.apply(1, state);
  EXPECT_TRUE(state.keyPressed(GLFW_KEY_B));
  EXPECT_FALSE(state.keyDown(GLFW_KEY_B)) << "released after the press in the same frame";
}

TEST(InputScript, KeyNamesAreGlfwsNames) {
  EXPECT_EQ(fw::core::keyCode("A"), GLFW_KEY_A);
  EXPECT_EQ(fw::core::keyCode("Z"), GLFW_KEY_Z);
  EXPECT_EQ(fw::core::keyCode("0"), GLFW_KEY_0);
  EXPECT_EQ(fw::core::keyCode("F12"), GLFW_KEY_F12);
  EXPECT_EQ(fw::core::keyCode("ESCAPE"), GLFW_KEY_ESCAPE);
  EXPECT_EQ(fw::core::keyCode("EQUAL"), GLFW_KEY_EQUAL);
  EXPECT_FALSE(fw::core::keyCode("a").has_value()) << "names are upper case, as GLFW_KEY_<NAME>";
  EXPECT_FALSE(fw::core::keyCode("F13").has_value());
  EXPECT_FALSE(fw::core::keyCode("F0").has_value());
}

TEST(InputScript, ErrorsNameFileLineAndField) {
  EXPECT_EQ(errorOf("{\"frame\": 1, \"key\": \"W\", \"action\": \"press\"}\n{\"frame\": -1, \"key\": \"W\", "
                    "\"action\": \"press\"}"),
            "script.jsonl:2: /frame: expected a finite number in [0, 4e+09], got the number -1");
  EXPECT_EQ(errorOf("{\"frame\": 1.5, \"key\": \"W\", \"action\": \"press\"}"),
            "script.jsonl:1: /frame: expected a frame number (an integer >= 0), got the number 1.5");
  EXPECT_EQ(errorOf("{\"frame\": 1, \"key\": \"w\", \"action\": \"press\"}"),
            "script.jsonl:1: /key: expected a key name (" + fw::core::keyNames() + "), got \"w\"");
  EXPECT_EQ(errorOf("{\"frame\": 1, \"button\": \"up\", \"action\": \"press\"}"),
            "script.jsonl:1: /button: expected left|right|middle, got \"up\"");
  EXPECT_EQ(errorOf("{\"frame\": 1, \"key\": \"W\", \"action\": \"hold\"}"),
            "script.jsonl:1: /action: expected press|release|tap, got \"hold\"");
  EXPECT_EQ(errorOf("{\"frame\": 1, \"button\": \"left\", \"action\": \"tap\"}"),
            "script.jsonl:1: /action: expected press|release (a button is held or not), got \"tap\"");
  EXPECT_EQ(errorOf("{\"frame\": 1, \"mouse\": [1]}"),
            "script.jsonl:1: /mouse: expected an array of 2 finite numbers, got an array of 1 element");
  EXPECT_EQ(errorOf("{\"frame\": 1}"),
            "script.jsonl:1: /: expected exactly one of \"key\", \"button\", \"mouse\", \"scroll\", got 0");
  EXPECT_EQ(errorOf("\n\n{\"frame\": 1, \"key\"\n"),
            "script.jsonl:3: /: expected one JSON object per line, got text that is not JSON");
  EXPECT_EQ(errorOf("[1, 2]"), "script.jsonl:1: /: expected one JSON object per line, got an array of 2 elements");
  EXPECT_EQ(errorOf("{\"key\": \"W\", \"action\": \"press\"}"),
            "script.jsonl:1: /frame: expected a frame number (an integer >= 0), got nothing (the key is missing)");
}

TEST(InputScript, EveryBadLineIsReportedNotOnlyTheFirst) {
  const std::string error = errorOf("{\"frame\": 1}\n{\"frame\": 2, \"key\": \"W\", \"action\": \"press\"}\n[3]\n");
  EXPECT_NE(error.find("script.jsonl:1:"), std::string::npos) << error;
  EXPECT_EQ(error.find("script.jsonl:2:"), std::string::npos) << error;
  EXPECT_NE(error.find("script.jsonl:3:"), std::string::npos) << error;
}

TEST(InputScript, AMissingFileIsNamed) {
  try {
    (void)InputScript::load("/nonexistent/input.jsonl");
    FAIL() << "no error";
  } catch (const fw::Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/input.jsonl: cannot read the input script");
  }
}

}  // namespace
