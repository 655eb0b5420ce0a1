# oracle::cgal: the exact collision verdict, the band flag and the exact contacts of docs/collision.md (CGAL, exact dyadic
# arithmetic), and CGAL's optimal oriented bounding box for judging fw::collision::fitOBB.
# CGAL lives in five translation units only (each ~20 s and ~1 GiB to compile): the verdict, its
# distance certificates, the optimal box, the contacts (depth from the exact hull), the exact
# distance of pairs with a hull collider; and the cylinder's bracketing prisms (exact_cylinder.cpp, Gmpzf only).
add_library(oracle_cgal src/exact_collide.cpp src/certified_distance.cpp src/optimal_box.cpp src/exact_contact.cpp
            src/exact_hull.cpp src/exact_cylinder.cpp)
add_library(oracle::cgal ALIAS oracle_cgal)
target_include_directories(oracle_cgal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oracle_cgal PUBLIC fw_collision PRIVATE CGAL::CGAL Eigen3::Eigen testbed_warnings)
# The live check of a world's collision step (no CGAL of its own: it calls the verdict above).
add_library(oracle_live src/live_check.cpp)
add_library(oracle::live ALIAS oracle_live)
target_link_libraries(oracle_live PUBLIC oracle_cgal fw_world PRIVATE testbed_warnings)
# The manifold rules (no CGAL of their own: each point is judged by the exact contact above).
target_sources(oracle_cgal PRIVATE src/judge_manifold.cpp)
