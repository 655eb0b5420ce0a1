// fw::scene::Image8, the plain 8-bit RGBA image that image files, the Vulkan read-backs
// (fw::render::RenderedImage) and the CPU shading reference's views all are; and decodeImage, the
// project's one image decoder (stb_image, compiled only in fw::scene, with static linkage), for the
// scene's textures: the GPU upload (fw::render::GpuScene) and the CPU reference read the same
// decoded bytes, as they read the same fw::MeshData.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace fw::scene {

/// An 8-bit RGBA image, rows top first (writePng's layout).
struct Image8 {
  std::uint32_t width = 0;         ///< pixels
  std::uint32_t height = 0;        ///< pixels
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes
};

/// An image file decoded to 8-bit RGBA (empty on failure), or why it could not be.
struct DecodedImage : Image8 {
  std::string failure;  ///< stb_image's reason when decoding failed, else empty
};

/// Decodes PNG/JPEG/TGA/BMP/... with stb_image, forced to 4 channels; never throws for a bad file
/// (the caller names it in its own error from `failure`).
[[nodiscard]] DecodedImage decodeImage(const std::filesystem::path& file);
/// The same for an image file's bytes in memory (a PNG from a data URI).
[[nodiscard]] DecodedImage decodeImage(std::span<const std::uint8_t> bytes);

}  // namespace fw::scene
