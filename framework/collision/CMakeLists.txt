# fw::collision: shapes (point, sphere, aabb, obb, capsule, bvh), pairwise tests in two
# implementations (robust, legacy), the Collider value and its dispatcher, and box fitting.
# The params layout table and the one SHAPE/ray JSON codec (shape_layout.hpp, shape_codec.hpp;
# shape_json.hpp for users of fw::json). No Vulkan: it builds and tests on any machine.
add_library(fw_collision
  src/collider.cpp
  src/robust.cpp
  src/gjk.cpp
  src/legacy.cpp
  src/fit.cpp
  src/broad_phase.cpp
  src/ray.cpp
  src/shape_layout.cpp
  src/shape_codec.cpp)
add_library(fw::collision ALIAS fw_collision)
target_include_directories(fw_collision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fw_collision PUBLIC fw_base glm::glm PRIVATE fw_json testbed_warnings Eigen3::Eigen)
