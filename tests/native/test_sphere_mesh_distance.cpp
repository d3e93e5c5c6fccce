// Closed-form checks of the sphere, round-cone and slab distances, and of the BVH queries.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "measure/sphere_mesh_distance.h"
#include "measure/triangle_mesh_distance.h"
#include "spheremesh/errors.h"

namespace spheremesh {
namespace {

Eigen::Vector4d sphere(double x, double y, double z, double r) { return {x, y, z, r}; }

// The definition itself: min over the simplex of |p - c(λ)| - r(λ), on a dense barycentric
// grid. An independent (slow, approximate from above) reference for the closed forms.
double dense_hull_distance(const Eigen::Vector3d& p, const std::vector<Eigen::Vector4d>& spheres, int steps) {
  double best = std::numeric_limits<double>::infinity();
  const int corners = static_cast<int>(spheres.size());
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; j <= (corners == 3 ? steps - i : 0); ++j) {
      const double b1 = double(i) / steps, b2 = corners == 3 ? double(j) / steps : 0.0;
      Eigen::Vector4d s = (1.0 - b1 - b2) * spheres[0] + b1 * spheres[1];
      if (corners == 3) s += b2 * spheres[2];
      best = std::min(best, (p - s.head<3>()).norm() - s[3]);
    }
  return best;
}

// The simplest primitive: outside, inside (negative) and the closest point on the surface.
TEST(SphereDistance, SignedDistanceAndClosestPoint) {
  const PrimitiveDistance outside = distance_to_sphere({3, 0, 4}, sphere(0, 0, 0, 2));
  EXPECT_DOUBLE_EQ(outside.signed_distance, 3.0);
  EXPECT_NEAR((outside.closest_point - Eigen::Vector3d(1.2, 0, 1.6)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(distance_to_sphere({0.5, 0, 0}, sphere(0, 0, 0, 2)).signed_distance, -1.5);
}

// A capsule (equal radii): beside the middle, the distance is to the cylinder; beyond an end,
// to the cap sphere. The most common edge in a sphere-mesh of a limb.
TEST(RoundConeDistance, CapsuleSideAndCaps) {
  const Eigen::Vector4d a = sphere(0, 0, 0, 0.5), b = sphere(4, 0, 0, 0.5);
  EXPECT_NEAR(distance_to_round_cone({2, 3, 0}, a, b).signed_distance, 2.5, 1e-12);
  EXPECT_NEAR(distance_to_round_cone({2, 0.2, 0}, a, b).signed_distance, -0.3, 1e-12);
  EXPECT_NEAR(distance_to_round_cone({7, 4, 0}, a, b).signed_distance, std::hypot(3, 4) - 0.5, 1e-12);
}

// A true cone (radii differ): a point along the outward normal of the tangent line at height d
// gets d, and its closest point is the tangent point, which a naive "project on the axis and
// interpolate the radius" formula gets wrong.
TEST(RoundConeDistance, ConeSideAlongTangentNormal) {
  const Eigen::Vector4d a = sphere(0, 0, 0, 2), b = sphere(10, 0, 0, 1);
  const double sine = 0.1, cosine = std::sqrt(1 - sine * sine);
  const Eigen::Vector3d normal(sine, cosine, 0);
  const Eigen::Vector3d tangent_point = Eigen::Vector3d(5, 0, 0) + 1.5 * normal;  // middle sphere r=1.5
  for (double height : {0.7, 3.0, -0.4}) {
    const PrimitiveDistance found = distance_to_round_cone(tangent_point + height * normal, a, b);
    EXPECT_NEAR(found.signed_distance, height, 1e-12);
    EXPECT_NEAR((found.closest_point - tangent_point).norm(), 0.0, 1e-9);
  }
}

// One sphere inside the other: the hull is the big sphere (the cone formula has no tangent
// line); also coincident centres and zero radii (a segment).
TEST(RoundConeDistance, DegenerateCases) {
  const Eigen::Vector4d big = sphere(0, 0, 0, 3), inner = sphere(1, 0, 0, 1);
  EXPECT_NEAR(distance_to_round_cone({0, 5, 0}, big, inner).signed_distance, 2.0, 1e-12);
  EXPECT_NEAR(distance_to_round_cone({0, 5, 0}, inner, big).signed_distance, 2.0, 1e-12);
  EXPECT_NEAR(distance_to_round_cone({0, 5, 0}, big, big).signed_distance, 2.0, 1e-12);
  const Eigen::Vector4d p0 = sphere(0, 0, 0, 0), p1 = sphere(2, 0, 0, 0);
  EXPECT_NEAR(distance_to_round_cone({1, 1, 1}, p0, p1).signed_distance, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(distance_to_round_cone({3, 0, 0}, p0, p1).signed_distance, 1.0, 1e-12);
}

// A slab (docs/design.md): a point above the face at height d over the centres' plane gets d - r.
TEST(SlabDistance, PointAboveFaceGetsHeightMinusRadius) {
  const Eigen::Vector4d a = sphere(0, 0, 0, 0.25), b = sphere(2, 0, 0, 0.25), c = sphere(0, 2, 0, 0.25);
  for (double d : {2.0, 0.3, 0.1, -1.5}) {
    const PrimitiveDistance found = distance_to_slab({0.5, 0.5, d}, a, b, c);
    EXPECT_NEAR(found.signed_distance, std::abs(d) - 0.25, 1e-12) << "height " << d;
    EXPECT_NEAR((found.closest_point - Eigen::Vector3d(0.5, 0.5, std::copysign(0.25, d))).norm(), 0, 1e-12);
  }
}

// Radii that differ tilt the face plane: a point along its normal gets its height above the
// tangent plane. Beyond an edge the distance is the edge's round cone.
TEST(SlabDistance, TiltedFaceAndEdgeRegion) {
  const Eigen::Vector4d a = sphere(0, 0, 0, 1), b = sphere(4, 0, 0, 0.5), c = sphere(0, 4, 0, 0.5);
  // The face normal n touches all three spheres: n.(b - a) = r_a - r_b, so n = (1/8, 1/8, nz).
  const Eigen::Vector3d n(0.125, 0.125, std::sqrt(1 - 2 * 0.015625));
  const Eigen::Vector3d on_face = Eigen::Vector3d(1, 1, 0) + 0.75 * n;  // the sphere at (1,1,0) has r = 0.75
  const PrimitiveDistance found = distance_to_slab(on_face + 0.6 * n, a, b, c);
  EXPECT_NEAR(found.signed_distance, 0.6, 1e-12);
  EXPECT_NEAR((found.closest_point - on_face).norm(), 0.0, 1e-9);
  const Eigen::Vector3d beyond_edge(2, -3, 0.2);
  EXPECT_NEAR(distance_to_slab(beyond_edge, a, b, c).signed_distance,
              distance_to_round_cone(beyond_edge, a, b).signed_distance, 1e-12);
}

// Collinear centres and a sphere swallowing the others: no face plane, the hull is that of the
// edges (or the big sphere). Triangles degenerate this way during decimation.
TEST(SlabDistance, CollinearAndSwallowedSpheres) {
  const Eigen::Vector4d a = sphere(0, 0, 0, 1), b = sphere(1, 0, 0, 0.5), c = sphere(3, 0, 0, 0.2);
  const Eigen::Vector3d p(1.5, 2, 0.5);
  EXPECT_NEAR(distance_to_slab(p, a, b, c).signed_distance, dense_hull_distance(p, {a, c}, 20000), 1e-7);
  const Eigen::Vector4d big = sphere(0, 0, 0, 5), small1 = sphere(1, 0, 0, 1), small2 = sphere(0, 1, 0, 1);
  EXPECT_NEAR(distance_to_slab({0, 0, 7}, big, small1, small2).signed_distance, 2.0, 1e-12);
}

// The closed forms against the definition on random primitives: catches sign and branch
// mistakes that hand-picked cases miss. The dense minimum is above the true one by at most
// (grid step · |d c / d λ| + |d r / d λ|) squared-order terms, hence the tolerance.
TEST(HullDistance, ClosedFormsMatchTheDefinitionOnRandomPrimitives) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-2, 2), radius(0, 1.2);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Eigen::Vector4d> spheres;
    for (int k = 0; k < 3; ++k) spheres.push_back(sphere(coordinate(random), coordinate(random), coordinate(random), radius(random)));
    const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
    const double cone = distance_to_round_cone(p, spheres[0], spheres[1]).signed_distance;
    const double cone_reference = dense_hull_distance(p, {spheres[0], spheres[1]}, 20000);
    EXPECT_LE(cone, cone_reference + 1e-12);
    EXPECT_NEAR(cone, cone_reference, 1e-5);
    const double slab = distance_to_slab(p, spheres[0], spheres[1], spheres[2]).signed_distance;
    const double slab_reference = dense_hull_distance(p, spheres, 400);
    EXPECT_LE(slab, slab_reference + 1e-12);
    EXPECT_NEAR(slab, slab_reference, 1e-3);
  }
}

SphereMesh random_sphere_mesh(std::mt19937& random) {
  std::uniform_real_distribution<double> coordinate(-5, 5), radius(0, 0.8);
  SphereMesh sphere_mesh;
  sphere_mesh.spheres.resize(60, 4);
  for (int s = 0; s < 60; ++s) sphere_mesh.spheres.row(s) << coordinate(random), coordinate(random), coordinate(random), radius(random);
  // Triangles over spheres 0..29, wire edges over 30..49, spheres 50..59 alone.
  sphere_mesh.triangles.resize(10, 3);
  for (int t = 0; t < 10; ++t) sphere_mesh.triangles.row(t) << 3 * t, 3 * t + 1, 3 * t + 2;
  sphere_mesh.edges.resize(10, 2);
  for (int e = 0; e < 10; ++e) sphere_mesh.edges.row(e) << 30 + 2 * e, 31 + 2 * e;
  return sphere_mesh;
}

// The BVH's pruning must never change the answer: compare with the loop over all primitives,
// inside and outside the union.
TEST(SphereMeshDistance, TreeQueryEqualsBruteForce) {
  std::mt19937 random(11);
  const SphereMesh sphere_mesh = random_sphere_mesh(random);
  const SphereMeshDistance distance(sphere_mesh);
  ASSERT_EQ(distance.primitives().size(), 30u);
  std::uniform_real_distribution<double> coordinate(-7, 7);
  int inside = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
    double brute_force = std::numeric_limits<double>::infinity();
    for (const SphereMeshPrimitive& primitive : distance.primitives())
      brute_force = std::min(brute_force, distance_to_primitive(sphere_mesh, primitive, p).signed_distance);
    const SphereMeshClosest found = distance.closest(p);
    ASSERT_EQ(found.signed_distance, brute_force);
    ASSERT_EQ(distance.signed_distance(p), brute_force);
    inside += brute_force < 0;
  }
  EXPECT_GT(inside, 10);  // the comparison covered inside points too
}

// A point inside the union gets a negative distance; one at the centre of a lone sphere gets -r.
TEST(SphereMeshDistance, InsideIsNegative) {
  SphereMesh sphere_mesh;
  sphere_mesh.spheres.resize(3, 4);
  sphere_mesh.spheres << 0, 0, 0, 1, 3, 0, 0, 1, 10, 0, 0, 0.5;
  sphere_mesh.edges.resize(1, 2);
  sphere_mesh.edges << 0, 1;
  sphere_mesh.triangles.resize(0, 3);
  const SphereMeshDistance distance(sphere_mesh);
  EXPECT_NEAR(distance.signed_distance({1.5, 0.2, 0}), -0.8, 1e-12);
  EXPECT_NEAR(distance.signed_distance({10, 0, 0}), -0.5, 1e-12);
  EXPECT_NEAR(distance.signed_distance({5, 0, 0}), 1.0, 1e-12);
  const SphereMeshClosest closest = distance.closest({10, 0, 2});
  EXPECT_EQ(closest.primitive.kind, PrimitiveKind::sphere);
  EXPECT_EQ(closest.primitive.index, 2);
}

// Bad input is rejected with InputError, not a crash; an empty sphere-mesh answers +inf.
TEST(SphereMeshDistance, RejectsBadInputAndAcceptsEmpty) {
  SphereMesh bad;
  bad.spheres.resize(1, 4);
  bad.spheres << 0, 0, 0, -1;
  EXPECT_THROW(SphereMeshDistance{bad}, InputError);
  const SphereMeshDistance empty{SphereMesh{}};
  EXPECT_EQ(empty.signed_distance({0, 0, 0}), std::numeric_limits<double>::infinity());
}

// The triangle-mesh tree against brute force, on a random soup with slivers and repeated corners.
TEST(TriangleMeshDistance, TreeQueryEqualsBruteForce) {
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-3, 3);
  TriangleMesh mesh;
  mesh.vertices.resize(300, 3);
  for (int v = 0; v < 300; ++v) mesh.vertices.row(v) << coordinate(random), coordinate(random), coordinate(random);
  mesh.vertices.row(299) = mesh.vertices.row(298);  // a zero-area triangle below
  mesh.triangles.resize(100, 3);
  for (int t = 0; t < 100; ++t) mesh.triangles.row(t) << 3 * t, 3 * t + 1, 3 * t + 2;
  const TriangleMeshDistance distance(mesh);
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
    double brute_force = std::numeric_limits<double>::infinity();
    for (int t = 0; t < 100; ++t) {
      const Eigen::Vector3d q = closest_point_on_triangle(p, mesh.vertices.row(3 * t).transpose(),
                                                          mesh.vertices.row(3 * t + 1).transpose(),
                                                          mesh.vertices.row(3 * t + 2).transpose());
      brute_force = std::min(brute_force, (q - p).norm());
    }
    ASSERT_EQ(distance.closest(p).distance, brute_force);
  }
}

// Point-triangle regions: face, edge and corner.
TEST(TriangleMeshDistance, ClosestPointRegions) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR((closest_point_on_triangle({0.2, 0.3, 5}, a, b, c) - Eigen::Vector3d(0.2, 0.3, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((closest_point_on_triangle({1, 1, 0}, a, b, c) - Eigen::Vector3d(0.5, 0.5, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((closest_point_on_triangle({-1, -1, 1}, a, b, c) - a).norm(), 0, 1e-15);
}

}  // namespace
}  // namespace spheremesh
