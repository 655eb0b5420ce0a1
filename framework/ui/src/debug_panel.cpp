// DebugPanel: the window and its controls (the tables are panel_tables.cpp).
#include "fw/ui/debug_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <string>

#include "panel_widgets.hpp"

namespace fw::ui {
namespace detail {

std::string keyed(std::string_view name, int key) {
  std::string label(name);
  label.append(" [").push_back(static_cast<char>(key));
  label.push_back(']');
  return label;
}

void remember(Rects& rects, std::string label) {
  const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
  rects.emplace_back(std::move(label), ControlRect{{min.x, min.y}, {max.x, max.y}});
}

}  // namespace detail

namespace {

using detail::keyed;
using detail::Rects;
using detail::remember;

/// True when `key` went down this frame and no ImGui text field has the keyboard.
bool keyPressed(int key) { return !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed(key, false); }

constexpr std::array<const char*, 3> kDepthModeNames = {"tested", "x-ray", "hidden-line"};

/// Pause and single step.
void drawRunControls(const PanelData& data, PanelRequests& requests, Rects& rects) {
  bool paused = data.paused;
  const std::string pause = keyed("Pause", keys::kPause);
  if (ImGui::Checkbox(pause.c_str(), &paused)) requests.paused = paused;
  remember(rects, pause);
  ImGui::SameLine();
  const std::string step = keyed("Step", keys::kStep);
  if (ImGui::Button(step.c_str())) requests.step = true;
  remember(rects, step);
  ImGui::SameLine();
  ImGui::Text("frame %llu", static_cast<unsigned long long>(data.frame));
}

/// A combo over `names` (nothing when empty).
void drawSelector(const char* name, int key, const std::vector<std::string>& names, std::size_t current,
                  std::optional<std::size_t>& request, Rects& rects) {
  if (names.empty()) return;
  const std::string label = keyed(name, key);
  const char* shown = current < names.size() ? names[current].c_str() : "?";
  // The combo's box, as BeginCombo lays it out (once open, ImGui's last item is in its popup).
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const ControlRect box{{at.x, at.y}, {at.x + ImGui::CalcItemWidth(), at.y + ImGui::GetFrameHeight()}};
  rects.emplace_back(label, box);
  if (ImGui::BeginCombo(label.c_str(), shown)) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (ImGui::Selectable(names[i].c_str(), i == current)) request = i;
      remember(rects, std::string(name) + " " + names[i]);
    }
    ImGui::EndCombo();
  }
}

/// The colour of PanelData::messages: an orange red that reads on the panel's dark background.
const ImVec4 kMessageColour(1.0f, 0.45f, 0.3f, 1.0f);

/// The light count: a logarithmic slider over 1 .. kMaxLights.
void drawLights(const PanelData& data, PanelRequests& requests, Rects& rects) {
  const std::string label = std::string("Lights [") + static_cast<char>(keys::kFewerLights) + "/" +
                            static_cast<char>(keys::kMoreLights) + "]";
  int lights = static_cast<int>(std::clamp<std::uint32_t>(data.lightCount, 1, kMaxLights));
  if (ImGui::SliderInt(label.c_str(), &lights, 1, static_cast<int>(kMaxLights), "%d",
                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp)) {
    requests.lightCount = static_cast<std::uint32_t>(lights);
  }
  remember(rects, label);
}

/// Depth mode radio buttons, the BVH switch and its depth range.
void drawWireframeControls(const PanelData& data, PanelRequests& requests, Rects& rects) {
  const auto current = static_cast<std::size_t>(data.depthMode);
  ImGui::TextUnformatted(keyed("Depth mode", keys::kDepthMode).c_str());
  for (std::size_t m = 0; m < kDepthModeNames.size(); ++m) {
    ImGui::SameLine();
    if (ImGui::RadioButton(kDepthModeNames[m], m == current)) requests.depthMode = static_cast<debug::DepthMode>(m);
    remember(rects, kDepthModeNames[m]);
  }

  bool tree = data.treeShown;
  const std::string treeLabel = keyed("BVH boxes", keys::kTree);
  if (ImGui::Checkbox(treeLabel.c_str(), &tree)) requests.treeShown = tree;
  remember(rects, treeLabel);

  const int deepest = std::max(0, data.treeDeepest);
  int low = std::clamp(data.treeDepths.min, 0, deepest), high = std::clamp(data.treeDepths.max, low, deepest);
  const std::string range =
      std::string("BVH depths [") + static_cast<char>(keys::kShallower) + " " + static_cast<char>(keys::kDeeper) + "]";
  if (ImGui::DragIntRange2(range.c_str(), &low, &high, 0.1f, 0, deepest, "from %d", "to %d",
                           ImGuiSliderFlags_AlwaysClamp)) {
    low = std::clamp(low, 0, deepest);  // ImGui leaves a range without limits when deepest is 0
    requests.treeDepths = debug::DepthRange{low, std::clamp(high, low, deepest)};
  }
  remember(rects, range);
}

/// The next index of a list of `count`, wrapping (nullopt when there is no other).
std::optional<std::size_t> next(std::size_t current, std::size_t count) {
  if (count < 2) return std::nullopt;
  return current + 1 < count ? current + 1 : 0;
}

/// The shortcut keys: each asks for what a click on its control asks for. Read whether or not the
/// window is open (collapsed, scrolled), so the keys always work.
void readShortcutKeys(const PanelData& data, PanelRequests& requests) {
  if (keyPressed(keys::kPause)) requests.paused = !data.paused;
  if (keyPressed(keys::kStep)) requests.step = true;
  if (keyPressed(keys::kMode)) requests.mode = next(data.mode, data.modes.size());
  if (keyPressed(keys::kView)) requests.view = next(data.view, data.views.size());
  const std::uint32_t lights = std::clamp<std::uint32_t>(data.lightCount, 1, kMaxLights);
  if (keyPressed(keys::kFewerLights) && lights > 1) requests.lightCount = lights / 2;
  if (keyPressed(keys::kMoreLights) && lights < kMaxLights) requests.lightCount = std::min(kMaxLights, lights * 2);
  if (keyPressed(keys::kDepthMode)) {
    const std::size_t mode = static_cast<std::size_t>(data.depthMode);
    requests.depthMode = static_cast<debug::DepthMode>((mode + 1) % kDepthModeNames.size());
  }
  if (keyPressed(keys::kTree)) requests.treeShown = !data.treeShown;
  const int deepest = std::max(0, data.treeDeepest);
  const int low = std::clamp(data.treeDepths.min, 0, deepest), high = std::clamp(data.treeDepths.max, low, deepest);
  if (keyPressed(keys::kShallower) && high > low) requests.treeDepths = debug::DepthRange{low, high - 1};
  if (keyPressed(keys::kDeeper) && high < deepest) requests.treeDepths = debug::DepthRange{low, high + 1};
}

}  // namespace

bool PanelRequests::empty() const {
  return !paused && !step && !depthMode && !treeShown && !treeDepths && wireframes.empty() && !lightCount && !mode &&
         !view;
}

PanelRequests DebugPanel::draw(const PanelData& data) {
  rects_.clear();
  PanelRequests requests;
  readShortcutKeys(data, requests);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::min(500.0f, display.x * 0.6f), std::clamp(display.y - 16.0f, 120.0f, 720.0f)),
                           ImGuiCond_FirstUseEver);
  if (ImGui::Begin(kWindowName)) {
    for (const std::string& message : data.messages) {
      ImGui::PushStyleColor(ImGuiCol_Text, kMessageColour);
      ImGui::TextWrapped("%s", message.c_str());
      ImGui::PopStyleColor();
    }
    if (!data.messages.empty()) ImGui::Separator();
    drawRunControls(data, requests, rects_);
    drawSelector("Mode", keys::kMode, data.modes, data.mode, requests.mode, rects_);
    drawSelector("View", keys::kView, data.views, data.view, requests.view, rects_);
    drawLights(data, requests, rects_);
    ImGui::Separator();
    drawWireframeControls(data, requests, rects_);
    ImGui::Separator();
    detail::drawColliderTable(data, requests, rects_);
    detail::drawContactTable(data);
    detail::drawPassTimes(data);
  }
  ImGui::End();
  return requests;
}

std::optional<ControlRect> DebugPanel::controlRect(std::string_view label) const {
  for (const auto& [name, rect] : rects_) {
    if (name == label) return rect;
  }
  return std::nullopt;
}

}  // namespace fw::ui
