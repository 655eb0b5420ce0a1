// The lighting benchmark's tables and plots: lights.md, and per sweep x size a gnuplot data file,
// script and (gnuplot on the PATH) PNG of the shading ms against the light count.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rows.hpp"

namespace bench::lights {

/// lights.md: per sweep x size, the shading ms of every mode against the light count (with the
/// measured coverage and each mode's ratio to the kernel), then ns per light-pixel.
void writeMarkdown(const std::filesystem::path& file, const std::vector<Row>& rows, const std::vector<std::string>& modes,
                   const std::vector<std::string>& sweeps, const std::vector<Size>& sizes);

/// One gnuplot script (and data file) per sweep x size in `dir`; runs gnuplot when it is on the
/// PATH. Returns the PNGs written.
std::vector<std::filesystem::path> writePlots(const std::filesystem::path& dir, const std::vector<Row>& rows,
                                              const std::vector<std::string>& modes,
                                              const std::vector<std::string>& sweeps, const std::vector<Size>& sizes);

}  // namespace bench::lights
