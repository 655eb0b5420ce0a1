#include "moving_lights.hpp"

#include <algorithm>
#include <cmath>

namespace deferred_shading {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kGoldenAngle = 2.39996322972865332;  // pi (3 - sqrt 5): the sunflower spiral's step

/// The fractional part of i * k: a cheap, deterministic spread of light parameters over [0, 1).
double spread(std::uint32_t i, double k) {
  const double v = static_cast<double>(i) * k;
  return v - std::floor(v);
}

/// A saturated colour of hue `h` in [0, 1) (HSV with s = 0.7, v = 1).
glm::vec3 hueColour(double h) {
  const double s = 0.7;
  const double k[3] = {5.0, 3.0, 1.0};
  glm::dvec3 c;
  for (int j = 0; j < 3; ++j) {
    const double x = std::fmod(k[j] + h * 6.0, 6.0);
    c[j] = 1.0 - s * std::clamp(std::min(x, 4.0 - x), 0.0, 1.0);
  }
  return glm::vec3(c);
}
}  // namespace

std::vector<fw::scene::PointLight> movingLights(std::uint32_t count, std::uint64_t frame,
                                                const fw::scene::Bounds& area) {
  const glm::dvec3 lo(area.min), hi(area.max);
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const double rx = std::max(0.5 * (hi.x - lo.x), 0.5), rz = std::max(0.5 * (hi.z - lo.z), 0.5);
  const double spacing = std::sqrt(kPi * rx * rz / std::max<double>(count, 1.0));
  const double radius = std::clamp(1.5 * spacing, 0.35, 6.0);
  const double seconds = static_cast<double>(frame) / kFramesPerSecond;
  std::vector<fw::scene::PointLight> lights(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const double r = std::sqrt((i + 0.5) / count);  // even area density in the disc
    const double speed = (0.2 + 0.4 * spread(i, 0.6180339887)) * (i % 2 == 0 ? 1.0 : -1.0);  // rad/s
    const double angle = i * kGoldenAngle + speed * seconds;
    fw::scene::PointLight& light = lights[i];
    light.position =
        glm::vec3(centre.x + rx * r * std::cos(angle), lo.y + radius * (0.15 + 0.5 * spread(i, 0.7548776662)),
                  centre.z + rz * r * std::sin(angle));
    light.color = hueColour(spread(i, 0.3819660113));
    light.radius = static_cast<float>(radius);
    light.intensity = static_cast<float>(2.4 / radius);
  }
  return lights;
}

}  // namespace deferred_shading
