# fw::world: the colliders of a loaded scene, one per instance whose model has one, placed by the
# instance's world matrix and owned by the World; the per-frame collision step (movers against
# every other collider through the BVH broad phase, then the exact narrow phase) with begin / stay /
# end contact events and a state hash; move-and-slide of a mover (docs/motion.md). No Vulkan: it
# builds and tests on any machine.
fw_add_module(world
  SOURCES src/world.cpp src/step.cpp src/motion.cpp
  PUBLIC_DEPS fw_scene fw_collision glm::glm)
