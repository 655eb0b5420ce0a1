// Internal: the legacy (course) pair tests over float world forms, used by the dispatcher.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/pair_tests.hpp"

#include <glm/glm.hpp>

namespace fw::collision::legacy {

/// Float world forms, computed in float as the course did.
struct LPoint {
  glm::vec3 p;
};
struct LSphere {
  glm::vec3 c;
  float r;
};
struct LAabb {
  glm::vec3 min, max;
};
struct LObb {
  glm::vec3 min, max;
  glm::mat4 world;
};

[[nodiscard]] LPoint place(const Point& s, const glm::mat4& w);
[[nodiscard]] LSphere place(const Sphere& s, const glm::mat4& w);
[[nodiscard]] LAabb place(const Aabb& s, const glm::mat4& w);
[[nodiscard]] LObb place(const Obb& s, const glm::mat4& w);

[[nodiscard]] bool test(const LPoint& a, const LPoint& b);
[[nodiscard]] bool test(const LPoint& a, const LSphere& b);
[[nodiscard]] bool test(const LPoint& a, const LAabb& b);
[[nodiscard]] bool test(const LPoint& a, const LObb& b);
[[nodiscard]] bool test(const LSphere& a, const LSphere& b);
[[nodiscard]] bool test(const LSphere& a, const LAabb& b);
[[nodiscard]] bool test(const LSphere& a, const LObb& b);
[[nodiscard]] bool test(const LAabb& a, const LAabb& b);
[[nodiscard]] bool test(const LAabb& a, const LObb& b);
[[nodiscard]] bool test(const LObb& a, const LObb& b);

}  // namespace fw::collision::legacy
