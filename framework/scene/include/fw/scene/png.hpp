// fw::scene::writePng: the project's one PNG writer (stb_image_write is compiled only here, with
// static linkage, so that no other module defines its symbols again).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace fw::scene {

/// Writes 8-bit RGBA pixels (row-major, top row first, width*height*4 bytes); throws fw::Error.
void writePng(const std::filesystem::path& file, int width, int height, std::span<const std::uint8_t> rgba);

/// The same PNG as bytes in memory (for a data URI); throws fw::Error on a bad size.
[[nodiscard]] std::vector<std::uint8_t> encodePng(int width, int height, std::span<const std::uint8_t> rgba);

}  // namespace fw::scene
