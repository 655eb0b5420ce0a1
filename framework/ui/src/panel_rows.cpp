// fillWorldRows: copies the world's colliders and its last step's contacts into panel rows.
#include "fw/ui/panel_rows.hpp"

#include <algorithm>
#include <unordered_map>

namespace fw::ui {

void fillWorldRows(PanelData& data, const world::World& world, const world::StepResult& last,
                   const debug::Palette& palette) {
  std::unordered_map<std::uint32_t, bool> switches;
  for (const ColliderRow& row : data.colliders) switches.emplace(row.id, row.wireframe);

  data.contacts.clear();
  std::unordered_map<std::uint32_t, std::uint32_t> counts;
  for (const auto* events : {&last.begin, &last.stay}) {
    for (const world::Contact& c : *events) {
      data.contacts.push_back({c.id, c.a, c.b, events == &last.begin, c.trigger});
      ++counts[c.a];
      ++counts[c.b];
    }
  }
  std::sort(data.contacts.begin(), data.contacts.end(),
            [](const ContactRow& l, const ContactRow& r) { return std::tie(l.a, l.b) < std::tie(r.a, r.b); });

  data.frame = world.frame();
  data.colliders.clear();
  for (const world::InstanceId id : world.colliders()) {
    ColliderRow row;
    row.id = id;
    row.name = world.name(id);
    row.type = world.collider(id).type;
    row.role = world.role(id);
    row.bounds = world.bounds(id);
    const auto count = counts.find(id);
    row.contacts = count == counts.end() ? 0 : count->second;
    row.rgba8 = row.contacts > 0 ? palette.contact : palette.free;
    const auto kept = switches.find(id);
    row.wireframe = kept == switches.end() || kept->second;
    data.colliders.push_back(std::move(row));
  }
}

}  // namespace fw::ui
