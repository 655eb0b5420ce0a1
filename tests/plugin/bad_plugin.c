/* bad_plugin.c - collider plug-ins that misbehave on purpose, for tests/plugin. One source, built
 * once per BAD_MODE. Every variant answers ordinary cases (1 iff both shapes are points at the same
 * params, else 0) and misbehaves only on the TRIGGER case: shape a is a point at x = 666.
 *   BAD_MODE 1  segfault      (writes through a null pointer), with a batch entry point too
 *   BAD_MODE 2  hang          (spins forever)
 *   BAD_MODE 3  garbage       (returns 7)
 *   BAD_MODE 4  wrong ABI     (reports ABI version 999)
 * Built against include/testbed/collider_plugin.h alone, like a user's plug-in. */
#include "testbed/collider_plugin.h"

#if BAD_MODE == 4
TESTBED_PLUGIN_EXPORT unsigned long testbed_collider_abi_version(void) { return 999UL; }
#else
TESTBED_COLLIDER_PLUGIN_VERSION
#endif

static int isTrigger(const testbed_shape* a) { return a->type == TESTBED_SHAPE_POINT && a->params[0] == 666.0f; }

TESTBED_PLUGIN_EXPORT int testbed_collide(const testbed_shape* a, const testbed_shape* b) {
  if (isTrigger(a)) {
#if BAD_MODE == 1
    volatile int* nowhere = 0;
    *nowhere = 1;
#elif BAD_MODE == 2
    volatile unsigned long spin = 0;
    for (;;) ++spin;
#elif BAD_MODE == 3
    return 7;
#endif
  }
  return a->type == TESTBED_SHAPE_POINT && b->type == TESTBED_SHAPE_POINT && a->params[0] == b->params[0] &&
         a->params[1] == b->params[1] && a->params[2] == b->params[2];
}

#if BAD_MODE == 1
TESTBED_PLUGIN_EXPORT int testbed_collide_batch(const testbed_pair* pairs, unsigned long count, int* answers) {
  unsigned long i;
  for (i = 0; i < count; ++i) answers[i] = testbed_collide(pairs[i].a, pairs[i].b);
  return 0;
}
#endif
