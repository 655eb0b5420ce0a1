// Internal to fw::scene: an image file's header, read with stb_image's stbi_info (nothing decoded).
#pragma once

#include <filesystem>
#include <string>

namespace fw::scene::detail {

/// What stbi_info says about a file.
struct ImageInfo {
  bool ok = false;     ///< stb_image recognises the format and its header is readable
  int width = 0;       ///< pixels
  int height = 0;      ///< pixels
  int channels = 0;    ///< as stored in the file
  std::string reason;  ///< stb_image's failure reason when !ok
};

/// Reads the header of `file` (PNG, JPEG, BMP, TGA, ...).
[[nodiscard]] ImageInfo imageInfo(const std::filesystem::path& file);

}  // namespace fw::scene::detail
