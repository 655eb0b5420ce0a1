#include "texture.hpp"

#include <cmath>
#include <string>

#include "fw/base/error.hpp"
#include "fw/scene/image_file.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace oracle::cpu_shading {

LinearTexture LinearTexture::load(const std::filesystem::path& file, bool srgb) {
  // The scene's decoder (the scene data is all the reference shares with the GPU path): the texel
  // bytes are the ones the GPU was given.
  const fw::scene::DecodedImage image = fw::scene::decodeImage(file);
  if (!image.failure.empty()) {
    throw fw::Error("cpu_shading: cannot load texture '" + file.string() + "': " + image.failure);
  }
  LinearTexture t;
  t.width_ = image.width;
  t.height_ = image.height;
  // Decode table: the 256 byte values of one channel.
  double table[256];
  for (int b = 0; b < 256; ++b) table[b] = srgb ? srgbDecode(b / 255.0) : b / 255.0;
  const std::size_t count = std::size_t{t.width_} * t.height_;
  t.texels_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* p = image.rgba.data() + 4 * i;
    t.texels_[i] = {table[p[0]], table[p[1]], table[p[2]]};
  }
  return t;
}

LinearTexture LinearTexture::white() {
  LinearTexture t;
  t.width_ = t.height_ = 1;
  t.texels_ = {glm::dvec3(1.0)};
  return t;
}

glm::dvec3 LinearTexture::sample(glm::dvec2 uv) const {
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) uv = glm::dvec2(0.0);  // undefined on the GPU too
  const double u = uv.x * width_ - 0.5, v = uv.y * height_ - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const double a = u - fu, b = v - fv;  // weights of the i1 / j1 texels
  auto wrap = [](double i, std::uint32_t size) {
    const double m = std::fmod(i, static_cast<double>(size));
    return static_cast<std::size_t>(m < 0 ? m + size : m);
  };
  const std::size_t i0 = wrap(fu, width_), i1 = wrap(fu + 1.0, width_);
  const std::size_t j0 = wrap(fv, height_), j1 = wrap(fv + 1.0, height_);
  auto texel = [&](std::size_t i, std::size_t j) { return texels_[j * width_ + i]; };
  return (1 - a) * (1 - b) * texel(i0, j0) + a * (1 - b) * texel(i1, j0) + (1 - a) * b * texel(i0, j1) +
         a * b * texel(i1, j1);
}

}  // namespace oracle::cpu_shading
