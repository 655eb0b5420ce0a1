#include "fw/sample/catalog.hpp"

#include "fw/base/error.hpp"

namespace fw::sample {

const std::vector<SampleEntry>& catalog() {
  static const std::vector<SampleEntry> entries = {
      {"deferred_shading",
       "deferred shading step by step: the G-buffer, its views (keys 1-6), every render mode, 64 to 65,536 moving "
       "lights, and each frame's difference from the forward renderer as a heat map",
       "build/release/examples/deferred_shading/deferred_shading"},
      {"colliders_test",
       "the twelve models' colliders (AABB / OBB fits on keys 1 / 2), a player walking into them, red wireframes on "
       "contact and every verdict checked live by the exact oracle",
       "build/release/examples/colliders_test/colliders_test"},
      {"scene_integration",
       "a scene built entirely from JSON and reloaded while it runs: edit the file, see the change; a broken edit "
       "keeps the last good scene and shows scene-check's messages",
       "build/release/examples/scene_integration/scene_integration"},
      {"complete_example",
       "everything together: a capsule player under WASD that slides along obstacles with fitted OBBs (never through "
       "them), a follow camera, many moving lights in deferred shading, red wireframes on what it runs into",
       "build/release/examples/complete_example/complete_example"},
  };
  return entries;
}

const SampleEntry& catalogEntry(std::string_view name) {
  std::string names;
  for (const SampleEntry& e : catalog()) {
    if (e.name == name) return e;
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw Error("no sample named '" + std::string(name) + "': expected one of " + names);
}

}  // namespace fw::sample
