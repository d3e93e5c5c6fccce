// The decimation on shapes whose sphere-mesh is known: tubes become chains of edges, flat
// patches get points, thin boxes become sheets; and the record's invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>

#include "mesh_fixtures.h"
#include "spheremesh/approximation.h"
#include "spheremesh/decimation.h"
#include "spheremesh/errors.h"
#include "spheremesh/mesh_io.h"
#include "spheremesh/mesh_preparation.h"

using namespace spheremesh;

namespace {

Approximation approximate_with(const TriangleMesh& mesh, int spheres, double enrichment = 0.0) {
  DecimationOptions options;
  options.enrichment = enrichment;
  return approximate(mesh, spheres, options);
}

}  // namespace

// A closed capsule is the hull of two spheres: once its regions are longer than the tube is
// wide it must be a chain of wire edges along the axis, every sphere of the tube's radius.
TEST(Decimation, CapsuleBecomesAChainOfEdgesWithTheTubeRadius) {
  const double radius = 1.0, length = 8.0;
  const TriangleMesh capsule = fixtures::capsule(length, radius, 32, 64, 8);
  const Approximation result = approximate_with(capsule, 4);
  const SphereMesh& sm = result.level.sphere_mesh;
  ASSERT_EQ(sm.spheres.rows(), 4);
  EXPECT_EQ(sm.triangles.rows(), 0) << "a tube has no surface-like part";
  EXPECT_EQ(sm.edges.rows(), 3) << "four spheres along a tube make a chain of three edges";
  for (Eigen::Index s = 0; s < sm.spheres.rows(); ++s) {
    EXPECT_NEAR(sm.spheres(s, 3), radius, 0.1 * radius) << "sphere " << s;
    EXPECT_NEAR(std::hypot(sm.spheres(s, 1), sm.spheres(s, 2)), 0.0, 0.05 * radius) << "off axis";
    EXPECT_LE(std::abs(sm.spheres(s, 0)), length / 2 + 0.05);
  }
}

// A planar region has no width in its normal direction, so the bound forces radius 0 and the
// sphere-mesh is a plain triangle mesh in the plane.
TEST(Decimation, FlatPatchGetsPointsFromTheWidthBound) {
  const Approximation result = approximate_with(fixtures::flat_grid(20), 12);
  const SphereMesh& sm = result.level.sphere_mesh;
  ASSERT_EQ(sm.spheres.rows(), 12);
  for (Eigen::Index s = 0; s < sm.spheres.rows(); ++s) {
    EXPECT_EQ(sm.spheres(s, 3), 0.0);
    EXPECT_NEAR(sm.spheres(s, 2), 0.0, 1e-9);
  }
  EXPECT_GT(sm.triangles.rows(), 0);
}

// A thin closed box: its two large faces are close but not connected except along the rim.
// Enrichment links them across the thickness so that the result is a sheet of spheres of half
// the thickness in the mid-plane (a double-sided sheet), not two separate surfaces.
TEST(Decimation, ThinBoxWithEnrichmentBecomesADoubleSidedSheet) {
  const double thickness = 0.2;
  const TriangleMesh thin_box = fixtures::box(4.0, 4.0, thickness, 12);
  const Approximation result = approximate_with(thin_box, 10, 0.05);
  const SphereMesh& sm = result.level.sphere_mesh;
  ASSERT_EQ(sm.spheres.rows(), 10);
  EXPECT_GT(sm.triangles.rows(), 0) << "a sheet is made of triangles";
  for (Eigen::Index s = 0; s < sm.spheres.rows(); ++s) {
    EXPECT_NEAR(sm.spheres(s, 2), 0.0, 0.25 * thickness) << "sphere " << s << " off the mid-plane";
    EXPECT_NEAR(sm.spheres(s, 3), thickness / 2, 0.25 * thickness) << "sphere " << s;
  }
}

// Spheres must lie within the radius bound at every level: the bound is 3/4 of the region's
// directional width, and a region never is wider than the model.
TEST(Decimation, RadiiAreFiniteNonNegativeAndBounded) {
  const TriangleMesh sphere = fixtures::icosphere(3, 2.0);
  const PreparedMesh prepared = prepare_mesh(sphere);
  const CollapseHierarchy h = build_hierarchy(prepared.mesh, DecimationOptions{});
  ASSERT_EQ(h.min_spheres(), 1);
  for (Eigen::Index node = 0; node < h.node_spheres.rows(); ++node) {
    ASSERT_TRUE(h.node_spheres.row(node).allFinite());
    ASSERT_GE(h.node_spheres(node, 3), 0.0);
    ASSERT_LE(h.node_spheres(node, 3), 0.75 * 4.0 + 1e-9);
  }
  for (const double cost : h.collapse_cost) {
    ASSERT_TRUE(std::isfinite(cost));
    ASSERT_GE(cost, 0.0);
  }
  // The last sphere of a sphere is the sphere itself.
  const Eigen::RowVector4d root = h.node_spheres.row(h.node_count() - 1);
  EXPECT_NEAR(root.head<3>().norm(), 0.0, 0.02);
  EXPECT_NEAR(root[3], 2.0, 0.05);
}

// Stopping at k spheres and reading level k out of the whole record must agree: the record is
// the greedy sequence itself, not an approximation of it.
TEST(Decimation, LevelOfTheRecordEqualsDecimatingStraightToIt) {
  const PreparedMesh prepared = prepare_mesh(fixtures::capsule(6.0, 1.0, 16, 24, 4));
  const CollapseHierarchy whole = build_hierarchy(prepared.mesh, DecimationOptions{});
  for (const int k : {3, 17, 100}) {
    DecimationOptions straight;
    straight.target_spheres = k;
    const CollapseHierarchy partial = build_hierarchy(prepared.mesh, straight);
    ASSERT_EQ(partial.min_spheres(), k);
    const SphereMeshLevel a = extract_level(whole, k), b = extract_level(partial, k);
    EXPECT_EQ(a.sphere_mesh.spheres, b.sphere_mesh.spheres);
    EXPECT_EQ(a.sphere_mesh.edges, b.sphere_mesh.edges);
    EXPECT_EQ(a.sphere_mesh.triangles, b.sphere_mesh.triangles);
    EXPECT_EQ(a.vertex_sphere, b.vertex_sphere);
  }
}

// Two separate parts cannot merge without enrichment: the coarsest level has one sphere each,
// and asking for fewer is an error with a message, not a crash.
TEST(Decimation, SeparatePartsStayApartAndTooFewSpheresIsAnError) {
  TriangleMesh a = fixtures::icosphere(2, 1.0), b = fixtures::icosphere(2, 1.0, Eigen::Vector3d(5, 0, 0));
  TriangleMesh both;
  both.vertices.resize(a.vertices.rows() + b.vertices.rows(), 3);
  both.vertices << a.vertices, b.vertices;
  both.triangles.resize(a.triangles.rows() + b.triangles.rows(), 3);
  both.triangles << a.triangles, (b.triangles.array() + static_cast<int>(a.vertices.rows())).matrix();
  const Approximation result = approximate_with(both, 2);
  EXPECT_EQ(result.hierarchy.min_spheres(), 2);
  EXPECT_EQ(result.level.sphere_mesh.edges.rows(), 0);
  EXPECT_THROW(extract_level(result.hierarchy, 1), InputError);
  EXPECT_THROW(approximate_with(both, static_cast<int>(both.vertices.rows()) + 1), InputError);
}

// Flip prevention: replaying the record, no collapse may turn a surviving triangle of the
// complex over, whereas the same decimation without prevention does (so the check matters).
TEST(Decimation, CollapsesThatFlipATriangleAreRejected) {
  auto flips_in = [](const CollapseHierarchy& h, int stop_at_spheres) {
    const int n = h.leaf_count;
    std::vector<int> region(n);
    for (int i = 0; i < n; ++i) region[i] = i;
    int flips = 0;
    for (int k = 0; k < h.collapse_count() && n - k > stop_at_spheres; ++k) {
      const int u = h.children[k][0], v = h.children[k][1], w = n + k;
      for (Eigen::Index t = 0; t < h.mesh.triangles.rows(); ++t) {
        int c[3];
        for (int j = 0; j < 3; ++j) c[j] = region[h.mesh.triangles(t, j)];
        if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2]) continue;
        const int moving = (c[0] == u || c[0] == v) ? 0 : (c[1] == u || c[1] == v) ? 1 : (c[2] == u || c[2] == v) ? 2 : -1;
        if (moving < 0) continue;
        const int a = c[(moving + 1) % 3], b = c[(moving + 2) % 3];
        if (a == u || a == v || b == u || b == v) continue;  // degenerates into an edge
        const Eigen::Vector3d pa = h.node_spheres.row(a).head<3>(), pb = h.node_spheres.row(b).head<3>();
        const Eigen::Vector3d before = h.node_spheres.row(c[moving]).head<3>();
        const Eigen::Vector3d after = h.node_spheres.row(w).head<3>();
        flips += ((pa - before).cross(pb - before)).dot((pa - after).cross(pb - after)) < 0.0;
      }
      for (int i = 0; i < n; ++i)
        if (region[i] == u || region[i] == v) region[i] = w;
    }
    return flips;
  };
  const PreparedMesh prepared = prepare_mesh(read_mesh(SPHEREMESH_SOURCE_DIR "/data/elephant.off"));
  DecimationOptions unchecked;
  unchecked.prevent_flips = false;
  EXPECT_GT(flips_in(build_hierarchy(prepared.mesh, unchecked), 8), 0);
  EXPECT_EQ(flips_in(build_hierarchy(prepared.mesh, DecimationOptions{}), 8), 0);
}

// Bad options are reported, never turned into NaN costs.
TEST(Decimation, BadOptionsAreInputErrors) {
  const PreparedMesh prepared = prepare_mesh(fixtures::icosphere(1));
  DecimationOptions options;
  options.sigma = -1.0;
  EXPECT_THROW(build_hierarchy(prepared.mesh, options), InputError);
  options = {};
  options.enrichment = std::nan("");
  EXPECT_THROW(build_hierarchy(prepared.mesh, options), InputError);
  options = {};
  options.target_spheres = 1000000;
  EXPECT_THROW(build_hierarchy(prepared.mesh, options), InputError);
}

// The progress callback sees increasing fractions ending at 1, and can cancel.
TEST(Decimation, ProgressReportsAndCancels) {
  const PreparedMesh prepared = prepare_mesh(fixtures::icosphere(4));
  std::vector<double> seen;
  build_hierarchy(prepared.mesh, DecimationOptions{}, [&](double f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_GE(seen.size(), 2u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
  EXPECT_THROW(build_hierarchy(prepared.mesh, DecimationOptions{}, [](double) { return false; }), Cancelled);
}
