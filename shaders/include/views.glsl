// The frame views, as fw::render::DebugView numbers them (`--view`, keys 1-6 in a window). Colours
// (composite, albedo) are sRGB-encoded; the data views are written linear, round(255 * clamp(v, 0, 1)).
#ifndef TESTBED_VIEWS_GLSL
#define TESTBED_VIEWS_GLSL

const uint kViewComposite = 0u;  // the lit frame (lighting.glsl)
const uint kViewAlbedo = 1u;     // albedo (texture * instance colour), unlit
const uint kViewNormal = 2u;     // world normal * 0.5 + 0.5 (data)
const uint kViewPosition = 3u;   // world position over the scene's bounds (position_view.glsl) (data)
const uint kViewDepth = 4u;      // (z_view - near) / (far - near), grey (data)
const uint kViewSpecular = 5u;   // the specular intensity, grey (data)

#endif
