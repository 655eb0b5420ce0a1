// The wireframe generators against their analytic shapes: box edges are the collision module's own
// world corners (placed, sheared and mirrored matrices too), aabb edges its world bounds, sphere and
// capsule vertices at the radius from the centre or segment, silhouettes where view rays graze,
// point crosses of constant angular size.
#include "line_checks.hpp"

#include "fw/collision/collider.hpp"
#include "fw/collision/placed.hpp"
#include "fw/debug/wireframes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>
#include <vector>

namespace {

using namespace fw::collision;
using debug_test::floatTolerance;
using fw::debug::LineStyle;
using fw::debug::LineVertex;

/// The lines of `c` drawn from the module's placed form.
std::vector<LineVertex> linesOf(const Collider& c, const LineStyle& style = {}) {
  std::vector<LineVertex> out;
  fw::debug::appendPlaced(out, PlacedCollider::place(c), style);
  return out;
}

/// The distance from q to the segment a-b (the closest point by the clamped projection).
double segmentDistance(const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(q - (a + ab * t));
}

/// Eyes around a shape at `centre`: far, near, along the axes, oblique.
std::vector<glm::dvec3> eyesAround(const glm::dvec3& centre) {
  return {centre + glm::dvec3(30, 4, -7), centre + glm::dvec3(0, 0, 6), centre + glm::dvec3(-3.5, 2.2, 1.1),
          centre + glm::dvec3(0.3, -9, 0.2), centre + glm::dvec3(1e3, 2e2, -5e2)};
}

TEST(BoxLines, EdgesJoinTheModulesWorldCorners) {
  for (const auto& placing : debug_test::placings()) {
    SCOPED_TRACE(placing.name);
    const Collider c = Collider::obb({-1.0f, -0.5f, -2.0f}, {2.0f, 1.0f, 0.5f}, placing.world);
    const auto corners = std::get<PlacedObb>(PlacedCollider::place(c).form()).box.corners();
    debug_test::expectBoxEdges(linesOf(c), corners);
  }
}

TEST(AabbLines, EdgesAreTheWorldBoundsOfTheRotatedBox) {
  for (const auto& placing : debug_test::placings()) {
    SCOPED_TRACE(placing.name);
    const glm::vec3 lo(-1.0f, 0.25f, -2.0f), hi(2.0f, 1.0f, 0.5f);
    const Collider c = Collider::aabb(lo, hi, placing.world);
    // Oracle: the bounds of the 8 local corners placed in double.
    glm::dvec3 wlo(1e300), whi(-1e300);
    for (const glm::dvec3& k : debug_test::boxCorners(lo, hi)) {
      const glm::dvec3 p(glm::dmat4(placing.world) * glm::dvec4(k, 1.0));
      wlo = glm::min(wlo, p);
      whi = glm::max(whi, p);
    }
    debug_test::expectBoxEdges(linesOf(c), debug_test::boxCorners(wlo, whi));
    const auto module = std::get<WorldAabb>(PlacedCollider::place(c).form());
    EXPECT_LE(glm::length(module.min - wlo) + glm::length(module.max - whi), 1e-12);
  }
}

TEST(SphereLines, EveryVertexIsAtTheRadiusAndTheCirclesSpanTheAxisPlanes) {
  for (const auto& placing : debug_test::placings()) {
    SCOPED_TRACE(placing.name);
    const Collider c = Collider::sphere({0.5f, -1.0f, 2.0f}, 1.25f, placing.world);
    const auto s = std::get<WorldSphere>(PlacedCollider::place(c).form());
    LineStyle style;
    style.segments = 24;
    style.eye = s.centre + glm::dvec3(10, 3, -2);
    const std::vector<LineVertex> lines = linesOf(c, style);
    ASSERT_EQ(lines.size(), 2u * (3 * 24 + 24));
    const double tol = floatTolerance(glm::length(s.centre) + s.radius);
    for (const LineVertex& v : lines) EXPECT_NEAR(glm::length(glm::dvec3(v.position) - s.centre), s.radius, tol);
    // Great circle k lies in the plane through the centre across axis (k + 2) % 3.
    for (int k = 0; k < 3; ++k) {
      const int across = (k + 2) % 3;
      for (int i = 0; i < 2 * 24; ++i) {
        EXPECT_NEAR(lines[k * 48 + i].position[across], s.centre[across], tol) << "circle " << k;
      }
    }
  }
}

TEST(SphereLines, SilhouetteRaysGrazeTheSphereInThePlaneAcrossTheEyeDirection) {
  const WorldSphere s{{1.0, -2.0, 0.5}, 0.8};
  for (const glm::dvec3& eye : eyesAround(s.centre)) {
    LineStyle style;
    style.eye = eye;
    style.segments = 20;
    std::vector<LineVertex> lines;
    fw::debug::appendSphereSilhouette(lines, s, style);
    ASSERT_EQ(lines.size(), 40u);
    const double d2 = glm::dot(eye - s.centre, eye - s.centre);
    const glm::dvec3 n = glm::normalize(eye - s.centre);
    const double tol = floatTolerance(glm::length(eye) + glm::length(s.centre));
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const glm::dvec3 q(lines[i].position);
      const double graze = glm::dot(eye - q, eye - q);
      EXPECT_NEAR(graze, d2 - s.radius * s.radius, 2.0 * tol * std::sqrt(d2)) << "view ray does not graze";
      EXPECT_NEAR(glm::length(q - s.centre), s.radius, tol);
      EXPECT_NEAR(glm::dot(q - s.centre, n), s.radius * s.radius / std::sqrt(d2), tol) << "off the plane";
      if (i % 2 == 1 && i + 1 < lines.size()) {
        EXPECT_EQ(lines[i].position, lines[i + 1].position) << "open loop";
      }
    }
    EXPECT_EQ(lines.back().position, lines.front().position) << "the circle does not close";
  }
}

TEST(SphereLines, NoSilhouetteFromInside) {
  LineStyle style;
  style.eye = {0.1, 0.2, 0.0};
  std::vector<LineVertex> lines;
  fw::debug::appendSphereSilhouette(lines, {{0.0, 0.0, 0.0}, 1.0}, style);
  EXPECT_TRUE(lines.empty());
}

TEST(CapsuleLines, EveryVertexIsAtTheRadiusFromTheSegment) {
  for (const auto& placing : debug_test::placings()) {
    SCOPED_TRACE(placing.name);
    const Collider c = Collider::capsule({-1.0f, 0.0f, 0.5f}, {1.5f, 0.7f, -0.5f}, 0.6f, placing.world);
    const auto cap = std::get<WorldCapsule>(PlacedCollider::place(c).form());
    for (const glm::dvec3& eye : eyesAround((cap.p1 + cap.p2) * 0.5)) {
      LineStyle style;
      style.eye = eye;
      const std::vector<LineVertex> lines = linesOf(c, style);
      // Rings and half meridians (2 * 2n), four sides, and the silhouette.
      ASSERT_GE(lines.size(), 2u * (4 * 16 + 4));
      const double tol = floatTolerance(glm::length(cap.p1) + glm::length(cap.p2) + cap.radius);
      for (const LineVertex& v : lines) {
        EXPECT_NEAR(segmentDistance(glm::dvec3(v.position), cap.p1, cap.p2), cap.radius, tol);
      }
    }
  }
}

/// The outward unit normal of the capsule's surface at q (from the closest point of the segment).
glm::dvec3 capsuleNormal(const glm::dvec3& q, const WorldCapsule& c) {
  const glm::dvec3 ab = c.p2 - c.p1;
  const double t = std::clamp(glm::dot(q - c.p1, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::normalize(q - (c.p1 + ab * t));
}

TEST(CapsuleLines, SilhouetteRaysGrazeTheSurfaceAndTheArcsMeetTheSideLines) {
  const WorldCapsule cap{{-1.0, 0.2, 0.5}, {1.5, 0.7, -0.5}, 0.6};
  const double tol = floatTolerance(4.0);
  for (const glm::dvec3& eye : eyesAround((cap.p1 + cap.p2) * 0.5)) {
    LineStyle style;
    style.eye = eye;
    std::vector<LineVertex> lines;
    fw::debug::appendCapsuleSilhouette(lines, cap, style);
    ASSERT_FALSE(lines.empty());
    for (const LineVertex& v : lines) {
      const glm::dvec3 q(v.position);
      EXPECT_NEAR(segmentDistance(q, cap.p1, cap.p2), cap.radius, tol);
      EXPECT_NEAR(glm::dot(capsuleNormal(q, cap), glm::normalize(q - eye)), 0.0, 1e-5) << "the view ray crosses";
    }
    // The two side lines come first; every end of them is an end of an arc.
    if (lines.size() < 4 + 2 * 8) continue;  // seen along the axis: no side lines
    for (int end = 0; end < 4; ++end) {
      int meets = 0;
      for (std::size_t i = 4; i < lines.size(); ++i) {
        if (glm::length(glm::dvec3(lines[i].position - lines[end].position)) <= 10 * tol) ++meets;
      }
      EXPECT_GE(meets, 1) << "side line end " << end << " meets no arc";
    }
  }
}

/// The distance from q to the line through a and b.
double lineDistance(const glm::dvec3& q, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 u = glm::normalize(b - a);
  const glm::dvec3 r = q - a;
  return glm::length(r - u * glm::dot(r, u));
}

TEST(CylinderLines, RimsAreAtTheRadiusAndSideLinesGrazeTheLateralSurface) {
  const glm::dvec3 p1(-1.0, 0.2, 0.5), p2(1.5, 0.7, -0.5);
  const double r = 0.6;
  const glm::dvec3 axis = glm::normalize(p2 - p1);
  const glm::dvec3 e1 = perpendicularUnit(axis), e2 = glm::cross(axis, e1);
  const WorldCylinder cyl{p1, p2, e1 * r, e2 * r};
  const double tol = floatTolerance(4.0);
  for (const glm::dvec3& eye : eyesAround((p1 + p2) * 0.5)) {
    LineStyle style;
    style.eye = eye;
    std::vector<LineVertex> lines;
    fw::debug::appendCylinder(lines, cyl, style);
    ASSERT_GE(lines.size(), 2u * 2 * 16);  // two rims of 16 lines, then the side lines
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const glm::dvec3 q(lines[i].position);
      EXPECT_NEAR(lineDistance(q, p1, p2), r, tol);
      const double along = glm::dot(q - p1, axis);
      if (i < 2 * 2 * 16) {  // a rim: on a cap's plane
        EXPECT_NEAR(std::min(std::abs(along), std::abs(along - glm::length(p2 - p1))), 0.0, tol);
      } else {  // a side line: the view ray grazes (the radial normal is across it)
        const glm::dvec3 radial = glm::normalize(q - p1 - axis * along);
        EXPECT_NEAR(glm::dot(radial, glm::normalize(q - eye)), 0.0, 1e-5) << "the view ray crosses";
      }
    }
    // Outside the infinite cylinder the eye sees two side lines.
    if (lineDistance(eye, p1, p2) > r) {
      EXPECT_EQ(lines.size(), 2u * (2 * 16 + 2));
    }
  }
}

TEST(CapsuleLines, SeenAlongTheAxisTheOutlineIsTheNearCapsCircle) {
  const WorldCapsule cap{{0.0, 0.0, 0.0}, {0.0, 0.0, 2.0}, 0.5};
  LineStyle style;
  style.eye = {0.0, 0.0, -5.0};  // beyond p1
  std::vector<LineVertex> lines;
  fw::debug::appendCapsuleSilhouette(lines, cap, style);
  ASSERT_EQ(lines.size(), 2u * 16);
  for (const LineVertex& v : lines) {
    EXPECT_LT(v.position.z, 0.0f) << "a vertex off the near cap";
    EXPECT_NEAR(glm::length(glm::dvec3(v.position)), 0.5, floatTolerance(1.0));
  }
}

TEST(CapsuleLines, ZeroLengthIsDrawnAsItsSphere) {
  LineStyle style;
  style.eye = {4.0, 1.0, 2.0};
  std::vector<LineVertex> capsule, sphere;
  fw::debug::appendCapsule(capsule, {{1.0, 2.0, 3.0}, {1.0, 2.0, 3.0}, 0.7}, style);
  fw::debug::appendSphere(sphere, {{1.0, 2.0, 3.0}, 0.7}, style);
  ASSERT_EQ(capsule.size(), sphere.size());
  for (std::size_t i = 0; i < sphere.size(); ++i) EXPECT_EQ(capsule[i].position, sphere[i].position);
}

TEST(PointLines, CrossArmsFollowTheEyeDistanceAtConstantAngle) {
  const glm::dvec3 p(1.0, -2.0, 3.0);
  LineStyle style;
  style.pointPixels = 8.0;
  style.pixelsPerRadian = 900.0;
  for (const double distance : {0.5, 1.0, 2.0, 40.0}) {
    style.eye = p + glm::normalize(glm::dvec3(1, 2, 2)) * distance;
    std::vector<LineVertex> lines;
    fw::debug::appendPoint(lines, {p}, style);
    ASSERT_EQ(lines.size(), 6u);
    const double half = distance * std::tan(8.0 / 900.0);  // the arm subtends 8 pixels' angle
    for (int axis = 0; axis < 3; ++axis) {
      const glm::dvec3 a(lines[2 * axis].position), b(lines[2 * axis + 1].position);
      glm::dvec3 along(0.0);
      along[axis] = 1.0;
      EXPECT_NEAR(glm::length(b - a), 2.0 * half, floatTolerance(4.0));
      EXPECT_NEAR(glm::length(glm::cross(b - a, along)), 0.0, floatTolerance(4.0)) << "arm off axis " << axis;
      EXPECT_NEAR(glm::length((a + b) * 0.5 - p), 0.0, floatTolerance(4.0)) << "arm not centred";
    }
  }
}

TEST(Lines, EveryVertexCarriesTheStylesColourAndTag) {
  LineStyle style;
  style.rgba8 = fw::debug::packRgba8(1, 2, 3, 4);
  style.tag = 77;
  style.eye = {5.0, 5.0, 5.0};
  for (const Collider& c :
       {Collider::point({1, 1, 1}), Collider::sphere({0, 0, 0}, 1), Collider::aabb({0, 0, 0}, {1, 1, 1}),
        Collider::obb({0, 0, 0}, {1, 2, 3}), Collider::capsule({0, 0, 0}, {1, 0, 0}, 0.5f)}) {
    for (const LineVertex& v : linesOf(c, style)) {
      EXPECT_EQ(v.rgba8, 0x04030201u);
      EXPECT_EQ(v.tag, 77u);
    }
  }
}

}  // namespace
