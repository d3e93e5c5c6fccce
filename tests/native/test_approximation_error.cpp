// The paper's measures on shapes whose answers are known in closed form.
#include <gtest/gtest.h>

#include "closed_form_shapes.h"
#include "mesh_fixtures.h"
#include "spheremesh/approximation_error.h"
#include "spheremesh/errors.h"

namespace spheremesh {
namespace {

SphereMesh one_sphere(double radius) {
  SphereMesh sphere_mesh;
  sphere_mesh.spheres.resize(1, 4);
  sphere_mesh.spheres << 0, 0, 0, radius;
  sphere_mesh.edges.resize(0, 2);
  sphere_mesh.triangles.resize(0, 3);
  return sphere_mesh;
}

// How far the icosphere's flat faces sag inside the unit sphere: the depth of the face
// centroids (the deepest points of near-equilateral faces).
double tessellation_error(const TriangleMesh& mesh) {
  double worst = 0.0;
  for (int t = 0; t < mesh.triangles.rows(); ++t) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) centroid += mesh.vertices.row(mesh.triangles(t, k)).transpose() / 3.0;
    worst = std::max(worst, 1.0 - centroid.norm());
  }
  return worst;
}

const ErrorSampling kSampling{20000, 128};

// The mesh of a unit sphere against the sphere itself: only the tessellation separates them.
TEST(ApproximationError, IcosphereAgainstItsSphereIsTessellationError) {
  const TriangleMesh icosphere = test_shapes::icosphere(4, 1.0);
  const double sag = tessellation_error(icosphere);
  const ApproximationError error = measure_error(icosphere, one_sphere(1.0), kSampling);
  EXPECT_NEAR(error.bounding_box_diagonal, 2 * std::sqrt(3.0), 1e-3);
  EXPECT_LE(error.hausdorff, sag * 1.01);
  EXPECT_GT(error.hausdorff, sag * 0.5);
  EXPECT_LE(error.mean_input_to_approximation, sag);
  EXPECT_LE(error.mean_approximation_to_input, sag);
}

// Radius 0.9: every point of each surface is 0.1 from the other (up to the tessellation), so
// H = M12 = M21 = 0.1, i.e. 0.1 / BBD as a fraction of the diagonal.
TEST(ApproximationError, IcosphereAgainstSmallerSphereIsRadiusGap) {
  const TriangleMesh icosphere = test_shapes::icosphere(4, 1.0);
  const double sag = tessellation_error(icosphere);
  const ApproximationError error = measure_error(icosphere, one_sphere(0.9), kSampling);
  EXPECT_NEAR(error.hausdorff, 0.1, 1e-9 + 0.0);  // the vertices lie exactly at 1.0
  EXPECT_NEAR(error.mean_input_to_approximation, 0.1, sag);
  EXPECT_NEAR(error.mean_approximation_to_input, 0.1, sag);
  EXPECT_NEAR(100 * error.hausdorff / error.bounding_box_diagonal, 100 * 0.1 / (2 * std::sqrt(3.0)), 1e-3);
}

// The unit sphere against a hollow shell just inside it: the slabs of an icosahedron inscribed
// in radius 0.9 with spheres of radius 0.1, so the shell's outer side lies between 0.81 and 1
// from the centre and its inner wall (an enclosed void) about 0.2 deeper. The inner wall, which
// no one outside sees, is reported apart and not measured: the approximation is the filled
// union, whose surface is within 0.2 of the sphere, while the void's walls are over 0.3 from it.
TEST(ApproximationError, HollowShellIsMeasuredByItsOuterBoundary) {
  const SphereMesh shell = test_shapes::hollow_shell(0.9, 0.1);
  const ApproximationError error = measure_error(test_shapes::icosphere(4, 1.0), shell, kSampling);
  EXPECT_LT(error.max_approximation_to_input, 0.2);
  EXPECT_LT(error.max_input_to_approximation, 0.2);
  EXPECT_GT(error.max_enclosed_void_to_input, 0.3);
  EXPECT_GT(error.enclosed_void_area_fraction, 0.2);
  EXPECT_LT(error.enclosed_void_area_fraction, 0.5);
  // A single sphere encloses nothing.
  EXPECT_EQ(measure_error(test_shapes::icosphere(4, 1.0), one_sphere(0.9), kSampling).enclosed_void_area_fraction, 0.0);
}

// The same shell with one face a wall of no thickness (its three spheres of radius 0), which
// no boundary mesh can hold, against the icosahedron just inside the shell's centres: the
// input's copy of that face lies in the void, 0.0008 under the wall, whose other side is the
// exterior. The wall is outer boundary, so those points are at their distance to it (measured
// to the thick parts' outer side, as before this test, the maximum was 0.298). Every other face lies
// inside its slab, at most 0.1 from the outer side.
TEST(ApproximationError, WallOfNoThicknessIsOuterBoundary) {
  SphereMesh shell = test_shapes::hollow_shell(1.0, 0.1);
  for (int k = 0; k < 3; ++k) shell.spheres(shell.triangles(0, k), 3) = 0.0;
  const TriangleMesh input = test_shapes::icosphere(0, 0.999);
  const ApproximationError error = measure_error(input, shell, kSampling);
  EXPECT_LT(error.max_input_to_approximation, 0.11);
  EXPECT_GT(error.enclosed_void_area_fraction, 0.2);
}

// A meshed capsule against its two spheres and their edge (a round cone with equal radii):
// the sphere-mesh of a limb; errors are the capsule mesh's own sag only.
TEST(ApproximationError, MeshedCapsuleAgainstItsTwoSpheresAndEdge) {
  const double radius = 0.4, length = 3.0;
  const TriangleMesh capsule = test_shapes::capsule(radius, length, 96);
  ASSERT_GT(test_shapes::signed_volume(capsule), 0.0);
  SphereMesh sphere_mesh;
  sphere_mesh.spheres.resize(2, 4);
  sphere_mesh.spheres << 0, 0, 0, radius, 0, 0, length, radius;
  sphere_mesh.edges.resize(1, 2);
  sphere_mesh.edges << 0, 1;
  sphere_mesh.triangles.resize(0, 3);
  const double sag = radius * (1 - std::cos(M_PI / 96));  // across one facet of the ring
  const ApproximationError error = measure_error(capsule, sphere_mesh, kSampling);
  EXPECT_LE(error.hausdorff, 2 * sag);
  EXPECT_LE(error.mean_input_to_approximation, sag);
  EXPECT_LE(error.mean_approximation_to_input, sag);
  // Thinner radius: the gap is exact everywhere, as for the spheres.
  sphere_mesh.spheres(0, 3) = sphere_mesh.spheres(1, 3) = radius - 0.05;
  const ApproximationError thinner = measure_error(capsule, sphere_mesh, kSampling);
  EXPECT_NEAR(thinner.hausdorff, 0.05, 1e-9);
  EXPECT_NEAR(thinner.mean_input_to_approximation, 0.05, sag);
  EXPECT_NEAR(thinner.mean_approximation_to_input, 0.05, sag);
}

// A surface against itself is at distance 0; against a copy moved along a face normal, the
// offset. The triangle-mesh path (used for the QEM baseline) has no boundary mesh in it.
TEST(ApproximationError, TriangleMeshAgainstItselfAndAnOffsetCopy) {
  const TriangleMesh capsule = test_shapes::capsule(0.5, 2.0, 32);
  const ApproximationError same = measure_error(capsule, capsule, kSampling);
  EXPECT_LT(same.hausdorff, 1e-12);
  TriangleMesh moved = capsule;
  moved.vertices.col(0).array() += 0.01;  // smaller than any feature: every point moves 0.01 at most
  const ApproximationError shifted = measure_error(capsule, moved, kSampling);
  EXPECT_LE(shifted.hausdorff, 0.01 + 1e-12);
  EXPECT_GT(shifted.hausdorff, 0.009);
}

// Bad input: no area, no sample, no sphere.
TEST(ApproximationError, RejectsUnmeasurableInput) {
  const TriangleMesh icosphere = test_shapes::icosphere(1, 1.0);
  EXPECT_THROW(measure_error(icosphere, SphereMesh{}, kSampling), InputError);
  EXPECT_THROW(measure_error(icosphere, icosphere, ErrorSampling{0, 64}), InputError);
  TriangleMesh flat = icosphere;
  flat.vertices.setZero();
  EXPECT_THROW(measure_error(flat, icosphere, kSampling), InputError);
}

}  // namespace
}  // namespace spheremesh
