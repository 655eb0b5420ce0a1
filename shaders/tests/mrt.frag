#version 450
// Test shader (tests/gpu): a fragment stage with three colour outputs, so a pipeline over the GBuffer
// render-pass preset (position RGBA16F, normal RGBA16F, albedo RGBA8) is built and validated. Runs behind
// forward/forward.vert (same interface). The deferred renderer brings its own G-buffer shaders.
#extension GL_GOOGLE_include_directive : require
#include "forward_interface.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 2) in vec2 inUv;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outAlbedo;

void main() {
  outPosition = vec4(inWorldPosition, 1.0);
  outNormal = vec4(normalize(inWorldNormal), instance.shininess);
  outAlbedo = vec4(texture(albedoTexture, inUv).rgb * instance.colorSpecular.rgb, instance.colorSpecular.a);
}
