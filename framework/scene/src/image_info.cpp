// Image headers for the scene loader's texture check. stb_image is compiled here with static
// linkage (as in fw::gpu's texture loader), so the two copies cannot clash; only stbi_info is used.
#include "image_info.hpp"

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
