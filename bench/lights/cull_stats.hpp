// How many lights a tile cull and a cluster cull hand each covered pixel, on the CPU, from the
// reference's G-buffer: what the depth-complexity sweep is about (bench/README.md). Both use the
// bound that makes the difference, the stored points' world box and view-depth range (the tile's in
// `deferred-tiled`, each depth slice's in `deferred-clustered`, slices as cluster_cull.glsl's), and
// neither the planes nor the pads of the GPU tests: a count of candidates, not a proof.
#pragma once

#include <cstdint>
#include <vector>

#include "fw/scene/scene.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace bench::lights {

/// Candidate lights per covered pixel.
struct CullCounts {
  double tile = 0.0;     ///< lights touching the pixel's 16x16 tile's box and depth range
  double cluster = 0.0;  ///< lights touching its cluster's (tile x depth slice) box and depth range
};

/// The counts for `lights` of radius `radius` over `gbuffer` seen by `camera`, over every tile or an
/// even subsample of them (at most about 2e8 light tests per cull).
[[nodiscard]] CullCounts cullCounts(const oracle::cpu_shading::GBuffer& gbuffer, const fw::scene::Camera& camera,
                                    const std::vector<fw::scene::PointLight>& lights, double radius);

}  // namespace bench::lights
