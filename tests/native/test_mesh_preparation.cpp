// Cleaning flawed inputs (docs/data.md): each flaw is either repaired with a count in the report or
// rejected with a message; none crashes.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh_fixtures.h"
#include "spheremesh/errors.h"
#include "spheremesh/mesh_preparation.h"

using namespace spheremesh;

namespace {

double signed_volume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

}  // namespace

// The metric depends on the normals' sense: an inside-out closed mesh must be flipped back.
TEST(MeshPreparation, InsideOutClosedMeshIsFlipped) {
  TriangleMesh sphere = fixtures::icosphere(2);
  sphere.triangles.col(1).swap(sphere.triangles.col(2));
  ASSERT_LT(signed_volume(sphere), 0.0);
  const PreparedMesh prepared = prepare_mesh(sphere);
  EXPECT_GT(signed_volume(prepared.mesh), 0.0);
  EXPECT_EQ(prepared.report.inverted_components, 1);
}

// Some triangles wound the wrong way (a common export bug) are made to agree with the rest.
TEST(MeshPreparation, InconsistentTrianglesAreReoriented) {
  TriangleMesh sphere = fixtures::icosphere(2);
  const double volume = signed_volume(sphere);
  for (Eigen::Index t = 0; t < sphere.triangles.rows(); t += 7) std::swap(sphere.triangles(t, 1), sphere.triangles(t, 2));
  const PreparedMesh prepared = prepare_mesh(sphere);
  EXPECT_NEAR(signed_volume(prepared.mesh), volume, 1e-9);
  EXPECT_GT(prepared.report.reoriented_triangles, 0);
}

// Faces stored with their own copies of shared corners (STL, split normals) are welded back,
// so the box is one closed component; the map tells where each input vertex went.
TEST(MeshPreparation, DuplicateVerticesAreWelded) {
  const TriangleMesh box = fixtures::box(1, 1, 1, 2);
  const PreparedMesh prepared = prepare_mesh(box);
  EXPECT_EQ(prepared.mesh.vertices.rows(), 26);  // 6 * 9 grid points, shared borders once
  EXPECT_EQ(prepared.report.welded_vertices, 54 - 26);
  EXPECT_EQ(prepared.report.boundary_edges, 0);
  EXPECT_EQ(prepared.report.components, 1);
  for (Eigen::Index i = 0; i < box.vertices.rows(); ++i) {
    EXPECT_EQ(prepared.mesh.vertices.row(prepared.prepared_vertex[i]), box.vertices.row(i));
  }
}

// Unreferenced vertices, repeated corners and repeated triangles are dropped and counted;
// zero-area triangles are kept (they carry no weight) and counted.
TEST(MeshPreparation, DegenerateAndUnusedElementsAreDroppedAndCounted) {
  TriangleMesh mesh = fixtures::icosphere(1);
  const Eigen::Index n = mesh.vertices.rows(), m = mesh.triangles.rows();
  mesh.vertices.conservativeResize(n + 2, 3);
  mesh.vertices.row(n) << 9, 9, 9;                                  // unreferenced
  mesh.vertices.row(n + 1) = 0.5 * (mesh.vertices.row(0) + mesh.vertices.row(1));
  mesh.triangles.conservativeResize(m + 3, 3);
  mesh.triangles.row(m) << 0, 0, 1;                                 // repeated corner
  mesh.triangles.row(m + 1) = mesh.triangles.row(0);                // repeated triangle
  mesh.triangles.row(m + 2) << 0, static_cast<int>(n + 1), 1;       // zero area
  const PreparedMesh prepared = prepare_mesh(mesh);
  EXPECT_EQ(prepared.report.unreferenced_vertices, 1);
  EXPECT_EQ(prepared.report.degenerate_triangles, 1);
  EXPECT_EQ(prepared.report.duplicate_triangles, 1);
  EXPECT_EQ(prepared.report.zero_area_triangles, 1);
  EXPECT_EQ(prepared.prepared_vertex[n], -1);
  EXPECT_EQ(prepared.mesh.triangles.rows(), m + 1);
  EXPECT_FALSE(prepared.report.summary().empty());
}

// Open and non-manifold inputs are measured, not refused.
TEST(MeshPreparation, OpenAndNonManifoldEdgesAreReported) {
  TriangleMesh fan = fixtures::from_lists({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}},
                                          {{0, 1, 2}, {0, 3, 1}, {0, 1, 4}});
  const PreparedMesh prepared = prepare_mesh(fan);
  EXPECT_EQ(prepared.report.nonmanifold_edges, 1);  // edge 0-1 has three triangles
  EXPECT_EQ(prepared.report.boundary_edges, 6);
}

// Bad input is an error with a message, never a crash or a silent empty result.
TEST(MeshPreparation, BadInputIsRejectedWithAMessage) {
  TriangleMesh empty;
  EXPECT_THROW(prepare_mesh(empty), InputError);
  TriangleMesh bad_index = fixtures::icosphere(0);
  bad_index.triangles(3, 1) = 1000;
  try {
    prepare_mesh(bad_index);
    FAIL() << "no error for an index out of range";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("1000"), std::string::npos) << error.what();
  }
  TriangleMesh not_finite = fixtures::icosphere(0);
  not_finite.vertices(2, 0) = std::nan("");
  EXPECT_THROW(prepare_mesh(not_finite), InputError);
  TriangleMesh all_degenerate = fixtures::from_lists({{0, 0, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 1, 0}});
  EXPECT_THROW(prepare_mesh(all_degenerate), InputError);
}
