// The light list of `deferred-volumes` (set 2, binding 0): written by deferred/volume_cull.comp, read
// by deferred/light_volume.vert and, as VkDrawIndexedIndirectCommand, by the indirect draw of the
// proxies (fw::render::VolumeLighting, whose kCullCapacity must match). Define VOLUME_CULL_ACCESS
// (e.g. readonly) before including to qualify the block.
#ifndef VOLUME_CULL_ACCESS
#define VOLUME_CULL_ACCESS
#endif

/// Lights the list can hold; beyond that VolumeLighting draws every light without the cull.
const uint kCullCapacity = 65536u;

layout(std430, set = 2, binding = 0) VOLUME_CULL_ACCESS buffer VolumeCull {
  // VkDrawIndexedIndirectCommand of the proxies: instanceCount = the listed lights.
  uint indexCount;
  uint instanceCount;
  uint firstIndex;
  int vertexOffset;
  uint firstInstance;
  uint pad[3];
  // [0, kCullCapacity): the listed light indices, in instanceCount order;
  // [kCullCapacity, 2 kCullCapacity): per light, 1 once it is listed (cleared every frame).
  uint words[];
} culled;
