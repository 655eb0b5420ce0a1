// The one place stb_image_write's implementation is compiled (static linkage: no exported stbi_*
// symbols that could clash with libstb or another module).
#include "fw/scene/png.hpp"

#include "fw/base/error.hpp"

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <string>
#include <vector>

namespace fw::scene {

namespace {

/// Throws fw::Error (naming `what`) unless `rgba` is width x height RGBA pixels of a size PNG holds.
void checkPixels(const std::string& what, int width, int height, std::span<const std::uint8_t> rgba) {
  if (width <= 0 || height <= 0 || width > 65536 || height > 65536) {
    throw fw::Error(what + ": cannot write a PNG of " + std::to_string(width) + "x" + std::to_string(height) +
                    " pixels");
  }
  const auto needed = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u;
  if (rgba.size() != needed) {
    throw fw::Error(what + ": writePng expects " + std::to_string(needed) + " bytes of RGBA, got " +
                    std::to_string(rgba.size()));
  }
}

/// stbi_write_png_to_func's sink: appends to the std::vector<std::uint8_t> at `context`.
void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

void writePng(const std::filesystem::path& file, int width, int height, std::span<const std::uint8_t> rgba) {
  checkPixels(file.string(), width, height, rgba);
  if (stbi_write_png(file.string().c_str(), width, height, 4, rgba.data(), width * 4) == 0) {
    throw fw::Error(file.string() + ": cannot write the PNG (does the folder exist and is it writable?)");
  }
}

std::vector<std::uint8_t> encodePng(int width, int height, std::span<const std::uint8_t> rgba) {
  checkPixels("encodePng", width, height, rgba);
  std::vector<std::uint8_t> out;
  if (stbi_write_png_to_func(&appendBytes, &out, width, height, 4, rgba.data(), width * 4) == 0)
    throw fw::Error("encodePng: stb_image_write could not encode the image");
  return out;
}

}  // namespace fw::scene
