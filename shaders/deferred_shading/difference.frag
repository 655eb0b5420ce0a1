#version 450
// The "difference from forward" view of examples/deferred_shading (difference_heat_map.hpp): per
// pixel the largest R, G, B difference of two 8-bit frames, in steps, as check-render's heat map
// (black 0, dark blue within 2 steps, yellow to red from 3 to 32 steps and more: green
// 255 (32 - d) / 30 rounded half up), with a legend
// strip of the scale along the bottom.
#extension GL_GOOGLE_include_directive : require
#include "lighting.glsl"

layout(set = 0, binding = 0) uniform sampler2D frameImage;      // this frame, the current mode
layout(set = 0, binding = 1) uniform sampler2D referenceImage;  // the same frame, forward
layout(push_constant) uniform HeatMapPush {
  uint legendRows;  // rows of the legend at the bottom
  uint encodeSrgb;  // 1: UNORM target, write as is; 0: SRGB target, which encodes on store
} pc;

layout(location = 0) out vec4 outColor;

const float kTolerance = 2.0;     // docs/rendering.md: within 2 steps
const float kRed = 32.0;          // red from 32 steps on
const float kLegendSteps = 40.0;  // DifferenceHeatMap::kLegendSteps

vec3 heat(float steps) {
  if (steps <= 0.0) return vec3(0.0);
  if (steps <= kTolerance) return vec3(0.0, 0.0, 110.0 / 255.0);
  // 255 (32 - d) / 30 = 8.5 (32 - d): exact in float, so rounding half up is exact too.
  float green = floor(8.5 * max(kRed - steps, 0.0) + 0.5);
  return vec3(1.0, green / 255.0, 0.0);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(frameImage, 0);
  vec3 colour;
  if (p.y >= size.y - int(pc.legendRows)) {
    // The legend: x -> 0 .. kLegendSteps steps; white ticks at 2, 8, 16, 32 in the strip's upper half.
    float steps = floor(float(p.x) / float(size.x) * (kLegendSteps + 1.0));
    colour = heat(steps);
    bool upper = p.y < size.y - int(pc.legendRows) / 2;
    float ticks[4] = float[](2.0, 8.0, 16.0, 32.0);
    for (int i = 0; i < 4; ++i) {
      int x = int(ticks[i] / (kLegendSteps + 1.0) * float(size.x));
      if (upper && p.x == x) colour = vec3(1.0);
    }
  } else {
    vec3 a = round(texelFetch(frameImage, p, 0).rgb * 255.0);
    vec3 b = round(texelFetch(referenceImage, p, 0).rgb * 255.0);
    vec3 d = abs(a - b);
    colour = heat(max(d.r, max(d.g, d.b)));
  }
  outColor = vec4(pc.encodeSrgb == 1u ? colour : srgbDecode(colour), 1.0);
}
