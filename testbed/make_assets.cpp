// `testbed make-assets --out DIR`: writes our own primitive meshes (OBJ and glTF; the standard ones
// and the colliders test's), one glTF file holding the standard ones (for "ASSET" models with a
// "node"), a .glb, and a procedural palette texture.
// The files under scenes/assets/ were made with this command.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "fw/scene/png.hpp"
#include "fw/scene/primitives.hpp"

namespace {

/// A 256x256 checker of 8x8 cells whose colours walk a small palette, so that uv mapping,
/// orientation and texture filtering are all visible.
std::vector<std::uint8_t> paletteChecker(int size) {
  static const std::uint8_t kPalette[8][3] = {{230, 80, 70},  {240, 170, 60}, {235, 225, 90},  {110, 200, 90},
                                              {70, 180, 200}, {80, 110, 220}, {170, 100, 210}, {235, 235, 235}};
  std::vector<std::uint8_t> px(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 4u);
  const int cell = size / 8;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const int cx = x / cell, cy = y / cell;
      const auto& c = kPalette[(cx + 3 * cy) % 8];
      const bool dark = (cx + cy) % 2 == 1;
      std::uint8_t* p =
          &px[(static_cast<std::size_t>(y) * static_cast<std::size_t>(size) + static_cast<std::size_t>(x)) * 4u];
      for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(dark ? c[k] / 2 : c[k]);
      p[3] = 255;
    }
  }
  return px;
}

/// The command line of `testbed make-assets`.
struct MakeAssetsArgs {
  std::string out;
};

int runMakeAssets(const MakeAssetsArgs& args) {
  const std::filesystem::path out = args.out;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw testbed::UsageError("cannot create " + out.string() + ": " + ec.message());
  const auto meshes = fw::scene::standardPrimitives();
  auto every = meshes;
  for (auto& m : fw::scene::colliderTestPrimitives()) every.push_back(std::move(m));
  for (const auto& m : every) {
    fw::scene::writeObj(out / (m.name + ".obj"), m.mesh, m.name);
    fw::scene::writeGltf(out / (m.name + ".gltf"), {m});
    std::printf("%s: %zu vertices, %zu triangles\n", m.name.c_str(), m.mesh.positions.size(),
                m.mesh.indices.size() / 3);
  }
  fw::scene::writeGltf(out / "primitives.gltf", meshes);
  for (const auto& m : meshes) {
    if (m.name == "torus") fw::scene::writeGltf(out / "torus.glb", {m});
  }
  constexpr int kSize = 256;
  fw::scene::writePng(out / "palette.png", kSize, kSize, paletteChecker(kSize));
  std::printf("wrote %zu meshes, primitives.gltf, torus.glb and palette.png to %s\n", every.size(),
              out.string().c_str());
  return testbed::kExitOk;
}

/// `testbed make-assets`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "make-assets", "write the generated primitive meshes and texture (scenes/assets)", "--out DIR",
    R"(Writes the generated primitive meshes (cube, sphere, torus, cylinder, cone, capsule, plane,
composite, point) and the colliders test's (monkey, pyramid, knot) as DIR/<name>.obj and
DIR/<name>.gltf, the standard ones also all in DIR/primitives.gltf, the torus as DIR/torus.glb,
and the texture DIR/palette.png.)"};

}  // namespace

void testbed::addMakeAssetsCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runMakeAssets);
  cmd->add_option("--out", args->out, "output folder (created if missing)")->type_name("DIR")->required();
}
