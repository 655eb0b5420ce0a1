// The CPU shading reference's output, step 12 of reference.hpp: the numeric conversions the
// G-buffer formats and the 8-bit image use, the view names, and the 8-bit image of each view.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fw/base/error.hpp"
#include "stages.hpp"

namespace oracle::cpu_shading {

using fw::scene::Image8;

// ---- small conversions ----

double srgbEncode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

double srgbDecode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

double roundToHalf(double v) {
  if (!std::isfinite(v) || v == 0.0) return v;
  const double a = std::abs(v);
  // A half has 10 fraction bits; normal numbers from 2^-14, subnormals in steps of 2^-24.
  int exponent = 0;
  std::frexp(a, &exponent);  // a = m 2^exponent, m in [0.5, 1)
  const int e = std::max(exponent - 1, -14);
  const double quantum = std::ldexp(1.0, e - 10);
  const double r = std::nearbyint(a / quantum) * quantum;  // the default rounding mode: to nearest even
  if (r > 65504.0) return std::copysign(std::numeric_limits<double>::infinity(), v);
  return std::copysign(r, v);
}

std::uint8_t unorm8(double v) {
  if (!(v > 0.0)) return 0;  // NaN too
  if (v >= 1.0) return 255;
  return static_cast<std::uint8_t>(std::lround(v * 255.0));
}

// ---- views ----

// The names are the scene's (fw::scene::viewNames), in the enum's order.
const std::vector<std::string>& viewNames() { return fw::scene::viewNames(); }

View parseView(std::string_view name) { return static_cast<View>(fw::scene::viewIndex(name)); }

std::string_view viewName(View view) { return viewNames().at(static_cast<std::size_t>(view)); }

Image8 viewImage(const ReferenceImage& reference, View view) {
  if (view == View::Composite && reference.linear.empty()) {
    throw fw::Error("cpu_shading: the composite view needs an image rendered with Options::lighting");
  }
  Image8 img{reference.width, reference.height, {}};
  const std::size_t pixels = std::size_t{reference.width} * reference.height;
  img.rgba.resize(pixels * 4);
  const glm::u8vec3 clear = clearColor8(glm::vec3(reference.clearColor));
  const bool fromG = reference.options.fromGBuffer;
  const GBuffer& g = reference.gbuffer;
  const ReferenceCamera& cam = reference.camera;
  for (std::size_t p = 0; p < pixels; ++p) {
    std::uint8_t* out = &img.rgba[4 * p];
    out[3] = 255;
    if (!reference.coverage[p]) {
      out[0] = clear.r, out[1] = clear.g, out[2] = clear.b;
      continue;
    }
    glm::dvec3 c(0.0);
    bool encode = false;  // colours are sRGB-encoded, data views linear
    switch (view) {
      case View::Composite:
        c = reference.linear[p];
        encode = true;
        break;
      case View::Albedo:
        c = fromG ? glm::dvec3(g.albedo[p]) : reference.albedo[p];
        encode = true;
        break;
      case View::Normal: c = (fromG ? glm::dvec3(g.normal[p]) : reference.normal[p]) * 0.5 + 0.5; break;
      case View::Position: {
        const glm::dvec3 x = fromG ? glm::dvec3(g.position[p]) : reference.worldPosition[p];
        const glm::dvec3 lo(reference.bounds.min), extent = glm::dvec3(reference.bounds.max) - lo;
        for (int k = 0; k < 3; ++k) c[k] = extent[k] > 0.0 ? (x[k] - lo[k]) / extent[k] : 0.5;
        break;
      }
      case View::Depth: {
        const glm::dvec3 x = fromG ? glm::dvec3(g.position[p]) : reference.worldPosition[p];
        const double zView = -(cam.view * glm::dvec4(x, 1.0)).z;
        c = glm::dvec3((zView - cam.nearPlane) / (cam.farPlane - cam.nearPlane));
        break;
      }
      case View::Specular: c = glm::dvec3(fromG ? double(g.albedo[p].a) : reference.specular[p]); break;
    }
    for (int k = 0; k < 3; ++k) out[k] = unorm8(encode ? srgbEncode(c[k]) : c[k]);
  }
  return img;
}

}  // namespace oracle::cpu_shading
