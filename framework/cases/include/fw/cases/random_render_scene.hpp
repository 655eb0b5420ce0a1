// Seeded random render scenes for check-render (`testbed random-scenes`): scenes nobody wrote by
// hand, to look for cases the shipped ones miss. Each has a textured floor and 2-9 shapes; a third
// of the shapes have a random 3x4 matrix (shear, mirrors), the others random Euler angles and
// per-axis scales of either sign. The camera is random; a fifth of the time it grazes the floor, a
// third of the time it stands among the shapes (geometry cut by the near plane). 1 to 300 lights: a
// fifth around the camera (the camera inside their volumes), a fifth on the floor, radius 0.1 to
// 12 m, intensity up to 400 (saturated highlights). The size is 1-9 or 17-301 pixels wide and 1-9
// or 13-211 high unless fixed.
//
// Note: drawn with Python's random.Random (MT19937, init_by_array seeding, 53-bit doubles), so a
// seed gives the same scenes, byte for byte, as the Python script this generator replaced.
#pragma once

#include <cstdint>
#include <string>

namespace fw::cases {

/// The scene of `seed` as JSON text (the scene format of docs/formats.md, written as Python's
/// json.dump writes it); meshes and texture named `assets`/file. `width`/`height` 0: random.
[[nodiscard]] std::string randomRenderScene(std::uint64_t seed, const std::string& assets, std::uint32_t width,
                                            std::uint32_t height);

}  // namespace fw::cases
