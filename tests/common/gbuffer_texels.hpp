// The deferred G-buffer as the tests read it back (docs/rendering.md, "G-buffer": position and
// normal RGBA32F, albedo RGBA16F), and the one rule by which a read-back texel matches the CPU
// reference's stored value (oracle/cpu_shading, reference.hpp step 10):
//   position, normal  within float interpolation error: kFloatError times the scene's scale for a
//                     position, kFloatError for a unit normal (a half float's step was 5e-4);
//   shininess         exact (normal.w);
//   albedo, specular  within one half step plus a 16-bit texel's rounding (colour textures are
//                     decoded at load into R16G16B16A16_UNORM; the reference decodes exactly).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

#include "oracle/cpu_shading/reference.hpp"

namespace test_gbuffer {

/// Float interpolation error allowed, relative to the scene's scale (about 100 float steps).
inline constexpr double kFloatError = 1e-5;

/// RGBA32F texels from a read-back's bytes.
inline std::vector<glm::vec4> floatTexels(const std::vector<std::byte>& bytes) {
  std::vector<glm::vec4> out(bytes.size() / 16);
  std::memcpy(out.data(), bytes.data(), out.size() * 16);
  return out;
}

/// RGBA16F texels from a read-back's bytes, as floats.
inline std::vector<glm::vec4> halfTexels(const std::vector<std::byte>& bytes) {
  std::vector<glm::vec4> out(bytes.size() / 8);
  for (std::size_t i = 0; i < out.size(); ++i) {
    glm::uint64 packed = 0;
    std::memcpy(&packed, bytes.data() + 8 * i, 8);
    out[i] = glm::unpackHalf4x16(packed);
  }
  return out;
}

/// The spacing of half floats around `v`: 2^(e - 10), subnormals 2^-24.
inline double halfStep(double v) {
  const double a = std::abs(v);
  if (a < std::ldexp(1.0, -14)) return std::ldexp(1.0, -24);
  return std::ldexp(1.0, std::ilogb(a) - 10);
}

/// 1 + the largest |corner| of the reference's scene bounds: what float error is relative to.
inline double sceneScale(const oracle::cpu_shading::ReferenceImage& reference) {
  return 1.0 + std::max(glm::length(glm::dvec3(reference.bounds.min)), glm::length(glm::dvec3(reference.bounds.max)));
}

/// The read-back position texel matches the reference's pixel p (the rule above; w equal).
inline bool positionMatches(glm::vec4 position, const oracle::cpu_shading::GBuffer& g, std::size_t p, double scale) {
  bool ok = position.w == g.position[p].w;
  for (int k = 0; k < 3; ++k) ok = ok && std::abs(double(position[k]) - g.position[p][k]) <= kFloatError * scale;
  return ok;
}

/// The read-back normal texel matches the reference's pixel p (the rule above; shininess exact).
inline bool normalMatches(glm::vec4 normal, const oracle::cpu_shading::GBuffer& g, std::size_t p) {
  bool ok = normal.w == g.normal[p].w;
  for (int k = 0; k < 3; ++k) ok = ok && std::abs(double(normal[k]) - g.normal[p][k]) <= kFloatError;
  return ok;
}

/// The read-back albedo texel matches the reference's (the rule above).
inline bool albedoMatches(glm::vec4 albedo, const oracle::cpu_shading::GBuffer& g, std::size_t p) {
  bool ok = true;
  for (int k = 0; k < 4; ++k) {
    ok = ok && std::abs(double(albedo[k]) - g.albedo[p][k]) <= halfStep(g.albedo[p][k]) + 1.0 / 65535.0;
  }
  return ok;
}

}  // namespace test_gbuffer
