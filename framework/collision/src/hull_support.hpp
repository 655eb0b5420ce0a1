// Internal: the support vertices of two vertex sets (two placed hulls), by the widest SIMD target
// of the CPU (src/hull_support.cpp).
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <span>

namespace fw::collision::detail {

/// The two support vertices' indices: a's vertex with the largest v . d and b's with the largest
/// v . (-d), each the lowest index of equals.
struct SupportPair {
  std::size_t a = 0;  ///< into a.vertices
  std::size_t b = 0;  ///< into b.vertices
};

/// The support vertices of a along d and of b along -d (neither empty).
[[nodiscard]] SupportPair supportPair(std::span<const glm::dvec3> a, std::span<const glm::dvec3> b,
                                      const glm::dvec3& d);

}  // namespace fw::collision::detail
