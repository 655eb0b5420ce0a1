#version 450
// `deferred-clustered`, between the bin pass's count and fill (clustered_bin.comp): one thread per bin
// gives the bin its list, a range of the light-list buffer. A workgroup of 256 bins scans its counts
// in shared memory (saturating at 2^30, so no sum wraps) and takes its total with one atomicAdd on
// the buffer's counter; a workgroup takes at most push.groupLimit entries (the host sets it so that
// the number of workgroups times it stays below 2^32: the counter never wraps). A bin whose list
// would end beyond the group's share or beyond push.capacity gets first = capacity + 1, which marks
// it as not fitting (first + count > capacity): the fill pass then skips it and its tiles test every
// light, so no light is ever dropped.
#extension GL_GOOGLE_include_directive : require
#include "deferred_interface.glsl"
#include "cluster_cull.glsl"

layout(local_size_x = 256) in;

const uint kSaturated = 1u << 30;

shared uint prefix[256];  // inclusive prefix sums of the counts (saturating)
shared uint groupBase;

void main() {
  uint thread = gl_LocalInvocationIndex;
  uint bin = linearGroup() * 256u + thread;
  uvec2 grid = clusterBinGrid();
  bool real = bin < grid.x * grid.y;
  uint count = real ? min(binCounts[bin], kSaturated) : 0u;
  prefix[thread] = count;
  barrier();
  for (uint offset = 1u; offset < 256u; offset *= 2u) {
    uint add = thread >= offset ? prefix[thread - offset] : 0u;
    barrier();
    prefix[thread] = min(prefix[thread] + add, kSaturated);
    barrier();
  }
  uint total = min(prefix[255], push.groupLimit);
  if (thread == 0u) groupBase = atomicAdd(lists.binAllocated, total);
  barrier();
  if (!real) return;
  uint start = prefix[thread] - count;  // exclusive prefix within the group
  bool fits = prefix[thread] <= total && prefix[thread] <= push.capacity && groupBase <= push.capacity - prefix[thread];
  binRanges[bin] = uvec2(fits ? groupBase + start : push.capacity + 1u, count);
}
