// Where the compiled SPIR-V of shaders/ lives: env TESTBED_SHADER_DIR if set, else the build tree's
// shader folder (fixed at configure time).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace fw::gpu {

/// The folder holding <folder>/<name>.<stage>.spv files (the layout of shaders/, kept by the build).
[[nodiscard]] std::filesystem::path shaderDir();
/// `name` (e.g. "forward/forward.vert", its path under shaders/) resolved against shaderDir(), ".spv" appended when
/// missing; absolute paths are returned as given.
[[nodiscard]] std::filesystem::path shaderPath(const std::filesystem::path& name);
/// Reads a SPIR-V file; throws fw::Error naming the file (and TESTBED_SHADER_DIR) when it is missing.
[[nodiscard]] std::vector<std::uint32_t> readSpirv(const std::filesystem::path& file);

}  // namespace fw::gpu
