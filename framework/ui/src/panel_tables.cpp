// DebugPanel's tables: colliders (with their wireframe switches), current contacts, pass times.
#include <imgui.h>

#include <string>

#include "fw/collision/collider.hpp"
#include "panel_widgets.hpp"

namespace fw::ui::detail {
namespace {

constexpr ImGuiTableFlags kTableFlags =
    ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
constexpr float kTableHeight = 180.0f;  // pixels; longer tables scroll (only visible rows are drawn)

/// The colour as ImGui's float RGBA (red in the lowest byte, as debug::packRgba8 packs it).
ImVec4 unpack(std::uint32_t rgba8) {
  const auto channel = [&](int i) { return static_cast<float>((rgba8 >> (8 * i)) & 0xFFu) / 255.0f; };
  return {channel(0), channel(1), channel(2), channel(3)};
}

/// A world point as table text.
void point(const glm::vec3& p) { ImGui::Text("%.3g %.3g %.3g", p.x, p.y, p.z); }

/// One collider row: switch, id, name, type, role, bounds (min, max), contacts, colour swatch.
void drawColliderRow(const ColliderRow& row, PanelRequests& requests, Rects& rects) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::PushID(static_cast<int>(row.id));
  bool shown = row.wireframe;
  if (ImGui::Checkbox("##wireframe", &shown)) requests.wireframes.push_back({row.id, shown});
  remember(rects, "wireframe " + std::to_string(row.id));
  ImGui::TableNextColumn();
  ImGui::Text("%u", row.id);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted(row.name.c_str());
  ImGui::TableNextColumn();
  const std::string_view type = collision::shapeTypeName(row.type);
  ImGui::TextUnformatted(type.data(), type.data() + type.size());
  ImGui::TableNextColumn();
  const std::string_view role = scene::instanceRoleName(row.role);
  ImGui::TextUnformatted(role.data(), role.data() + role.size());
  ImGui::TableNextColumn();
  point(row.bounds.min);
  ImGui::TableNextColumn();
  point(row.bounds.max);
  ImGui::TableNextColumn();
  ImGui::Text("%u", row.contacts);
  ImGui::TableNextColumn();
  ImGui::ColorButton("##colour", unpack(row.rgba8), ImGuiColorEditFlags_NoTooltip, ImVec2(14.0f, 14.0f));
  ImGui::PopID();
}

}  // namespace

void drawColliderTable(const PanelData& data, PanelRequests& requests, Rects& rects) {
  ImGui::Text("Colliders: %zu", data.colliders.size());
  if (!ImGui::BeginTable("colliders", 9, kTableFlags, ImVec2(0.0f, kTableHeight))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  for (const char* name : {"show", "id", "name", "type", "role", "bounds min", "bounds max", "contacts", "colour"}) {
    ImGui::TableSetupColumn(name);
  }
  ImGui::TableHeadersRow();
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(data.colliders.size()));
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      drawColliderRow(data.colliders[static_cast<std::size_t>(i)], requests, rects);
    }
  }
  ImGui::EndTable();
}

void drawContactTable(const PanelData& data) {
  ImGui::Text("Contacts: %zu", data.contacts.size());
  if (data.contacts.empty()) return;
  if (!ImGui::BeginTable("contacts", 4, kTableFlags, ImVec2(0.0f, kTableHeight * 0.6f))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  for (const char* name : {"pair", "a", "b", "event"}) ImGui::TableSetupColumn(name);
  ImGui::TableHeadersRow();
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(data.contacts.size()));
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const ContactRow& c = data.contacts[static_cast<std::size_t>(i)];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%016llx", static_cast<unsigned long long>(c.pair));
      ImGui::TableNextColumn();
      ImGui::Text("%u", c.a);
      ImGui::TableNextColumn();
      ImGui::Text("%u", c.b);
      ImGui::TableNextColumn();
      ImGui::Text("%s%s", c.began ? "begin" : "stay", c.trigger ? " (trigger)" : "");
    }
  }
  ImGui::EndTable();
}

void drawPassTimes(const PanelData& data) {
  if (data.passTimes.empty()) {
    ImGui::TextUnformatted("GPU passes: not timed");
    return;
  }
  double total = 0.0;
  for (const core::PassTime& t : data.passTimes) total += t.milliseconds;
  ImGui::Text("GPU passes: %.3f ms", total);
  if (!ImGui::BeginTable("passes", 2, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) return;
  for (const core::PassTime& t : data.passTimes) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(t.pass.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%.3f ms", t.milliseconds);
  }
  ImGui::EndTable();
}

}  // namespace fw::ui::detail
