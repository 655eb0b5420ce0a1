// Image files: the headers for the scene loader's texture check and the project's one decoder
// (fw/scene/image_file.hpp). stb_image is compiled only here, with static linkage.
#include "image_info.hpp"

#include <cstdint>
#include <memory>

#include "fw/scene/image_file.hpp"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // inside stb's PNG decoder, which is inlined here
#include <stb_image.h>
#pragma GCC diagnostic pop

namespace fw::scene::detail {

ImageInfo imageInfo(const std::filesystem::path& file) {
  ImageInfo info;
  info.ok = stbi_info(file.string().c_str(), &info.width, &info.height, &info.channels) != 0;
  if (!info.ok) {
    const char* reason = stbi_failure_reason();
    info.reason = reason != nullptr ? reason : "unreadable image";
  } else if (info.width <= 0 || info.height <= 0) {
    info.ok = false;
    info.reason = "empty image";
  }
  return info;
}

}  // namespace fw::scene::detail

namespace fw::scene {

namespace {

/// What stbi_load* returned, as a DecodedImage.
DecodedImage decoded(stbi_uc* loaded, int width, int height) {
  DecodedImage image;
  const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(loaded, stbi_image_free);
  if (!pixels) {
    const char* reason = stbi_failure_reason();
    image.failure = reason != nullptr ? reason : "unknown error";
    return image;
  }
  image.width = static_cast<std::uint32_t>(width);
  image.height = static_cast<std::uint32_t>(height);
  image.rgba.assign(pixels.get(), pixels.get() + std::size_t{image.width} * image.height * 4);
  return image;
}

}  // namespace

DecodedImage decodeImage(const std::filesystem::path& file) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* loaded = stbi_load(file.string().c_str(), &width, &height, &channels, 4);
  return decoded(loaded, width, height);
}

DecodedImage decodeImage(std::span<const std::uint8_t> bytes) {
  if (bytes.size() > static_cast<std::size_t>(INT32_MAX)) return {{}, "image data over 2 GiB"};
  int width = 0, height = 0, channels = 0;
  stbi_uc* loaded = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width, &height, &channels, 4);
  return decoded(loaded, width, height);
}

}  // namespace fw::scene
