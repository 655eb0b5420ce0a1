// The debugger's line vertex (what the CPU line buffer holds and the GPU draws as a LINE_LIST),
// its packed colour, and a vertex range.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace fw::debug {

/// One end of a line: every two consecutive vertices of a buffer form one line (LINE_LIST).
/// Layout (20 bytes, no padding): position at 0, rgba8 at 12, tag at 16.
struct LineVertex {
  glm::vec3 position{0.0f};  ///< world position
  std::uint32_t rgba8 = 0;   ///< colour, red in the lowest byte (reads as R8G8B8A8_UNORM)
  std::uint32_t tag = 0;     ///< which collider (or kTreeTag) the line belongs to
};
static_assert(sizeof(LineVertex) == 20, "LineVertex is read by the vertex shader as 20 tightly packed bytes");

/// The tag of the broad-phase tree's node boxes (no collider has it).
inline constexpr std::uint32_t kTreeTag = 0xFFFFFFFFu;

/// Packs 8-bit channels, red in the lowest byte.
[[nodiscard]] constexpr std::uint32_t packRgba8(std::uint32_t r, std::uint32_t g, std::uint32_t b,
                                                std::uint32_t a = 255) {
  return (r & 0xFFu) | ((g & 0xFFu) << 8) | ((b & 0xFFu) << 16) | ((a & 0xFFu) << 24);
}

/// A run of vertices [first, first + count) of a buffer.
struct LineRange {
  std::uint32_t first = 0;  ///< first vertex
  std::uint32_t count = 0;  ///< number of vertices (0: nothing)

  /// True when the range holds no vertex.
  [[nodiscard]] bool empty() const { return count == 0; }
  /// One past the last vertex.
  [[nodiscard]] std::uint32_t end() const { return first + count; }
  /// The smallest range holding both (an empty range is the neutral element).
  [[nodiscard]] LineRange unite(const LineRange& other) const {
    if (empty()) return other;
    if (other.empty()) return *this;
    const std::uint32_t lo = first < other.first ? first : other.first;
    const std::uint32_t hi = end() > other.end() ? end() : other.end();
    return {lo, hi - lo};
  }
};

}  // namespace fw::debug
