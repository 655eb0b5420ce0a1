// ColliderShow::setColour, the hook colliders_test draws its live-check disagreements with and
// complete_example its move's blockers: a colour set for one collider wins over its contact flag,
// touches only that collider's vertices, lasts until reset, and is forgotten when it is removed.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>

#include "fw/base/error.hpp"
#include "fw/debug/collider_show.hpp"
#include "fw/debug/line_vertex.hpp"

namespace {

const std::uint32_t kMagenta = fw::debug::packRgba8(255, 0, 255);

/// True when every vertex of `id` has colour `rgba8` (and there is at least one).
bool allColoured(const fw::debug::ColliderShow& show, std::uint32_t id, std::uint32_t rgba8) {
  const fw::debug::LineRange r = show.range(id);
  if (r.empty()) return false;
  for (std::uint32_t i = r.first; i < r.first + r.count; ++i)
    if (show.vertices()[i].rgba8 != rgba8 || show.vertices()[i].tag != id) return false;
  return true;
}

TEST(ColliderShowColour, ASetColourWinsOverContactUntilResetAndOnlyForItsCollider) {
  const fw::debug::Palette palette;
  fw::debug::ColliderShow show(palette);
  show.set(0, fw::collision::Collider::sphere(glm::vec3(0.0f), 1.0f));
  show.set(1, fw::collision::Collider::obb(glm::vec3(-1.0f), glm::vec3(1.0f), glm::mat4(1.0f)));
  show.setContact(0, true);
  (void)show.update();
  ASSERT_TRUE(allColoured(show, 0, palette.contact));
  ASSERT_TRUE(allColoured(show, 1, palette.free));

  show.setColour(0, kMagenta);
  const fw::debug::LineRange changed = show.update();
  EXPECT_TRUE(allColoured(show, 0, kMagenta));
  EXPECT_TRUE(allColoured(show, 1, palette.free));
  EXPECT_EQ(changed.first, show.range(0).first) << "only collider 0's vertices are rewritten";
  EXPECT_EQ(changed.count, show.range(0).count);

  show.setContact(0, false);  // the contact flag changes underneath: the set colour stays
  (void)show.update();
  EXPECT_TRUE(allColoured(show, 0, kMagenta));
  show.setColour(0, std::nullopt);
  (void)show.update();
  EXPECT_TRUE(allColoured(show, 0, palette.free));

  show.setColour(1, kMagenta);
  show.remove(1);
  show.set(1, fw::collision::Collider::obb(glm::vec3(-1.0f), glm::vec3(1.0f), glm::mat4(1.0f)));
  (void)show.update();
  EXPECT_TRUE(allColoured(show, 1, palette.free)) << "a removed collider's colour is forgotten";
  EXPECT_THROW(show.setColour(7, kMagenta), fw::Error);
}

}  // namespace
