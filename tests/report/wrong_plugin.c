/* wrong_plugin.c - a collider plug-in wrong on purpose, for tests/report: it answers "collides" for
 * every pair, so every separated case of a differential run is wrong. Built against
 * include/testbed/collider_plugin.h alone, like a user's plug-in. */
#include "testbed/collider_plugin.h"

TESTBED_COLLIDER_PLUGIN_VERSION

TESTBED_PLUGIN_EXPORT const char* testbed_collider_name(void) { return "always-collides"; }

TESTBED_PLUGIN_EXPORT int testbed_collide(const testbed_shape* a, const testbed_shape* b) {
  (void)a;
  (void)b;
  return 1;
}
