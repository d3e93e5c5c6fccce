// The boundary mesh of a sphere-mesh's union: closed, outward, and close to the exact surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "closed_form_shapes.h"
#include "measure/sphere_mesh_distance.h"
#include "measure/surface_sampling.h"
#include "measure/triangle_mesh_distance.h"
#include "mesh_fixtures.h"
#include "spheremesh/boundary_mesh.h"
#include "spheremesh/errors.h"

namespace spheremesh {
namespace {

SphereMesh make_sphere_mesh(const std::vector<Eigen::Vector4d>& spheres, const std::vector<Eigen::Vector2i>& edges,
                            const std::vector<Eigen::Vector3i>& triangles) {
  SphereMesh sphere_mesh;
  sphere_mesh.spheres.resize(spheres.size(), 4);
  for (size_t i = 0; i < spheres.size(); ++i) sphere_mesh.spheres.row(i) = spheres[i].transpose();
  sphere_mesh.edges.resize(edges.size(), 2);
  for (size_t i = 0; i < edges.size(); ++i) sphere_mesh.edges.row(i) = edges[i].transpose();
  sphere_mesh.triangles.resize(triangles.size(), 3);
  for (size_t i = 0; i < triangles.size(); ++i) sphere_mesh.triangles.row(i) = triangles[i].transpose();
  return sphere_mesh;
}

// Every directed edge once and its reverse once: closed, edge-manifold and consistently
// oriented. Returns the Euler characteristic.
int expect_closed_oriented(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (int t = 0; t < mesh.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) ++directed[{mesh.triangles(t, k), mesh.triangles(t, (k + 1) % 3)}];
  int bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    bad += count != 1 || reverse == directed.end() || reverse->second != 1;
  }
  EXPECT_EQ(bad, 0) << "edges used other than once in each direction";
  return static_cast<int>(mesh.vertices.rows()) - static_cast<int>(directed.size() / 2) +
         static_cast<int>(mesh.triangles.rows());
}

// Hausdorff distance between the boundary mesh and the exact surface, both ways: mesh samples
// against the exact signed distance, and exact surface points against the mesh.
double hausdorff_to_exact(const TriangleMesh& mesh, const SphereMeshDistance& exact,
                          const std::vector<Eigen::Vector3d>& exact_surface_points) {
  double worst = 0.0;
  const Vertices samples = sample_surface(mesh, 50000);
  for (int s = 0; s < samples.rows(); ++s) worst = std::max(worst, std::abs(exact.signed_distance(samples.row(s).transpose())));
  const TriangleMeshDistance to_mesh(mesh);
  for (const auto& p : exact_surface_points) worst = std::max(worst, to_mesh.closest(p).distance);
  return worst;
}

// A single sphere: the vertices lie on it (they are moved onto the exact surface), the mesh is
// a closed oriented sphere (Euler characteristic 2) enclosing about 4π/3.
TEST(BoundaryMesh, UnitSphereIsClosedAndOnTheSurface) {
  const SphereMesh one = make_sphere_mesh({{0, 0, 0, 1}}, {}, {});
  const BoundaryMesh boundary = boundary_mesh(one, 32);
  EXPECT_NEAR(boundary.cell_size, 2.0 / 32, 1e-12);
  ASSERT_GT(boundary.mesh.triangles.rows(), 1000);
  for (int v = 0; v < boundary.mesh.vertices.rows(); ++v)
    ASSERT_NEAR(boundary.mesh.vertices.row(v).norm(), 1.0, 1e-6);
  EXPECT_EQ(expect_closed_oriented(boundary.mesh), 2);
  EXPECT_NEAR(test_shapes::signed_volume(boundary.mesh), 4 * M_PI / 3, 0.01 * 4 * M_PI / 3);
}

// A capsule, a tapered cone and a slab joined to a sphere (a concave crease where they meet):
// the Hausdorff distance to the exact surface stays within one cell, and shrinks with it.
TEST(BoundaryMesh, HausdorffToExactSurfaceWithinOneCell) {
  const SphereMesh shape = make_sphere_mesh(
      {{0, 0, 0, 0.5}, {3, 0, 0, 0.5}, {3, 2, 0, 0.2}, {0, 2, 0.3, 0.3}, {5, 0, 0, 0.9}, {1.5, -2, 0, 0.6}},
      {{1, 4}, {0, 5}}, {{0, 1, 2}, {0, 2, 3}});
  const SphereMeshDistance exact(shape);
  // Exact surface points: random points pushed onto the surface of their nearest primitive,
  // kept when no other primitive covers them.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-1.5, 6.5);
  std::vector<Eigen::Vector3d> on_surface;
  while (on_surface.size() < 20000) {
    const SphereMeshClosest found = exact.closest({coordinate(random), coordinate(random) - 1, coordinate(random) - 3});
    if (std::abs(exact.signed_distance(found.closest_point)) < 1e-9) on_surface.push_back(found.closest_point);
  }
  double previous = std::numeric_limits<double>::infinity();
  for (int resolution : {48, 96, 192}) {
    const BoundaryMesh boundary = boundary_mesh(exact, resolution);
    EXPECT_EQ(expect_closed_oriented(boundary.mesh), 2) << "one closed genus-0 surface";
    const double hausdorff = hausdorff_to_exact(boundary.mesh, exact, on_surface);
    RecordProperty("hausdorff_in_cells_at_" + std::to_string(resolution), std::to_string(hausdorff / boundary.cell_size));
    EXPECT_LT(hausdorff, boundary.cell_size) << "resolution " << resolution;
    EXPECT_LT(hausdorff, previous);
    previous = hausdorff;
  }
}

// A hollow shell: the slabs of an icosahedron whose spheres (radius 0.1, centres on the unit
// sphere) are far too small to fill it, the shape decimation leaves on thick parts. Its union's
// boundary has an outer side and an enclosed void inside; every triangle facing the centre (an
// outward normal pointing in, toward the void) must be marked, and no other. With one slab
// removed, the void opens to the outside through a hole of many cells: nothing is enclosed.
TEST(BoundaryMesh, MarksTheInsideOfAHollowShellAsAnEnclosedVoid) {
  const SphereMesh shell = test_shapes::hollow_shell(1.0, 0.1);
  EXPECT_TRUE(boundary_mesh(shell, 48).on_enclosed_void.empty()) << "only marked when asked for";
  const BoundaryMesh boundary = boundary_mesh(shell, 48, true);
  const TriangleMesh& mesh = boundary.mesh;
  ASSERT_EQ(boundary.on_enclosed_void.size(), static_cast<size_t>(mesh.triangles.rows()));
  int void_count = 0, wrong = 0;
  for (int t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)), b = mesh.vertices.row(mesh.triangles(t, 1)),
                          c = mesh.vertices.row(mesh.triangles(t, 2));
    const bool faces_centre = (b - a).cross(c - a).dot(a + b + c) < 0.0;
    void_count += boundary.on_enclosed_void[t];
    wrong += boundary.on_enclosed_void[t] != faces_centre;
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(void_count, mesh.triangles.rows() / 5);

  SphereMesh open_shell = shell;
  open_shell.triangles = shell.triangles.topRows(shell.triangles.rows() - 1);
  const BoundaryMesh open_boundary = boundary_mesh(open_shell, 48, true);
  EXPECT_EQ(std::count(open_boundary.on_enclosed_void.begin(), open_boundary.on_enclosed_void.end(), true), 0);
}

// The hollow shell with one face a wall of no thickness (its spheres of radius 0): the mesh
// cannot hold the wall, but the flood fill stops at it, so the void stays enclosed. A point just
// outside the wall is in the exterior, one just inside (or the centre) is not, and neither is
// a point inside a slab.
TEST(BoundaryMesh, ReachesExteriorStopsAtWallsOfNoThickness) {
  SphereMesh shell = test_shapes::hollow_shell(1.0, 0.1);
  for (int k = 0; k < 3; ++k) shell.spheres(shell.triangles(0, k), 3) = 0.0;
  const SphereMeshDistance distance(shell);
  const BoundaryMesh boundary = boundary_mesh(distance, 48, true);
  EXPECT_GT(std::count(boundary.on_enclosed_void.begin(), boundary.on_enclosed_void.end(), true), 0);
  Eigen::Vector3d corner[3];
  for (int k = 0; k < 3; ++k) corner[k] = shell.spheres.row(shell.triangles(0, k)).head<3>().transpose();
  const Eigen::Vector3d centroid = (corner[0] + corner[1] + corner[2]) / 3.0;
  const Eigen::Vector3d outward = (corner[1] - corner[0]).cross(corner[2] - corner[0]).normalized();
  ASSERT_GT(outward.dot(centroid), 0.0);
  const double offset = 1e-3 * boundary.cell_size;
  EXPECT_TRUE(reaches_exterior(boundary, distance, centroid + offset * outward));
  EXPECT_FALSE(reaches_exterior(boundary, distance, centroid - offset * outward));
  EXPECT_FALSE(reaches_exterior(boundary, distance, Eigen::Vector3d::Zero()));
  EXPECT_TRUE(reaches_exterior(boundary, distance, 1.25 * centroid));
  EXPECT_FALSE(reaches_exterior(boundary, distance, Eigen::Vector3d(3.0, 0.0, 0.0))) << "outside the grid";
  // Far outside: its cell index would overflow an int (undefined behaviour, found by the
  // hierarchy_mesh fuzzer, whose input is kept in its corpus).
  EXPECT_FALSE(reaches_exterior(boundary, distance, Eigen::Vector3d(6.8e14, 0.0, 0.0)));
  const Eigen::Vector3d in_slab = shell.spheres.row(shell.triangles(5, 0)).head<3>().transpose();
  EXPECT_FALSE(reaches_exterior(boundary, distance, in_slab));
  EXPECT_THROW(reaches_exterior(boundary_mesh(distance, 48), distance, centroid), InputError);
}

// Bad resolutions are refused; an empty sphere-mesh gives an empty mesh.
TEST(BoundaryMesh, RejectsBadResolutionAndAcceptsEmpty) {
  const SphereMesh one = make_sphere_mesh({{0, 0, 0, 1}}, {}, {});
  EXPECT_THROW(boundary_mesh(one, 1), InputError);
  EXPECT_THROW(boundary_mesh(one, 100000), InputError);
  EXPECT_EQ(boundary_mesh(SphereMesh{}, 16).mesh.triangles.rows(), 0);
}

}  // namespace
}  // namespace spheremesh
