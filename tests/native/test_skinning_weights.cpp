// Skinning weights (docs/skinning.md): partition of unity, locality, invariance, components.
#include <gtest/gtest.h>

#include <cmath>

#include "input_error_message.h"
#include "skinning_test_shapes.h"
#include "spheremesh/errors.h"
#include "spheremesh/skinning_weights.h"

using namespace spheremesh;

namespace {

struct Rig {
  CollapseHierarchy hierarchy;
  SphereMeshLevel level;
};

Rig tube_rig(int spheres) {
  Rig rig{test::whole_hierarchy(test::tube(6.0, 0.5, 50, 16)), {}};
  rig.level = extract_level(rig.hierarchy, spheres);
  return rig;
}

// The level and mesh mapped by x -> scale * x + shift (radii scaled too).
Rig moved_rig(const Rig& rig, double scale, const Eigen::Vector3d& shift) {
  Rig moved = rig;
  moved.hierarchy.mesh.vertices =
      ((rig.hierarchy.mesh.vertices * scale).rowwise() + shift.transpose()).eval();
  Spheres& spheres = moved.level.sphere_mesh.spheres;
  spheres.leftCols<3>() = ((spheres.leftCols<3>() * scale).rowwise() + shift.transpose()).eval();
  spheres.col(3) *= scale;
  return moved;
}

void expect_partition_of_unity(const SkinningWeights& w) {
  ASSERT_TRUE(w.weights.allFinite());
  EXPECT_GE(w.weights.minCoeff(), 0.0);
  for (Eigen::Index i = 0; i < w.weights.rows(); ++i)
    EXPECT_NEAR(w.weights.row(i).sum(), 1.0, 1e-9) << "vertex " << i;
}

// The rig's mesh and level with `extra` vertices added in sphere 0's region and
// `extra_triangles` (indices into the grown vertex list) added to the mesh.
struct GrownRig {
  TriangleMesh mesh;
  SphereMeshLevel level;
};

GrownRig with_extra_vertices(const Rig& rig, const std::vector<Eigen::Vector3d>& extra,
                             const std::vector<Eigen::Vector3i>& extra_triangles) {
  GrownRig grown{rig.hierarchy.mesh, rig.level};
  const Eigen::Index n = grown.mesh.vertices.rows(), m = grown.mesh.triangles.rows();
  grown.mesh.vertices.conservativeResize(n + static_cast<Eigen::Index>(extra.size()), 3);
  for (size_t k = 0; k < extra.size(); ++k) grown.mesh.vertices.row(n + k) = extra[k].transpose();
  grown.mesh.triangles.conservativeResize(m + static_cast<Eigen::Index>(extra_triangles.size()), 3);
  for (size_t k = 0; k < extra_triangles.size(); ++k)
    grown.mesh.triangles.row(m + k) = extra_triangles[k].transpose();
  grown.level.vertex_sphere.resize(grown.mesh.vertices.rows(), 0);
  return grown;
}

// Vertices without area have only their screening term in the system, on its diagonal: each
// gets weight 1 on its closest primitive, and the rest of the mesh keeps its weights.
void expect_extra_vertices_held_rigidly(const Rig& rig, const GrownRig& grown) {
  const Vertices& vertices = rig.hierarchy.mesh.vertices;
  const SkinningWeights reference = SkinningSolver(rig.hierarchy.mesh).weights(rig.level, vertices, 4);
  const SkinningWeights w = SkinningSolver(grown.mesh).weights(grown.level, grown.mesh.vertices, 4);
  expect_partition_of_unity(w);
  const std::vector<int> closest = closest_control_primitives(grown.mesh.vertices, grown.level);
  for (Eigen::Index i = vertices.rows(); i < grown.mesh.vertices.rows(); ++i) {
    EXPECT_EQ(w.primitives(i, 0), closest[i]) << "vertex " << i;
    EXPECT_EQ(w.weights(i, 0), 1.0) << "vertex " << i;
  }
  EXPECT_EQ(w.primitives.topRows(vertices.rows()), reference.primitives);
  EXPECT_LT((w.weights.topRows(vertices.rows()) - reference.weights).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace

// Linear blend skinning is only an affine combination when every vertex's weights sum to 1;
// the sparse top-K output must keep that after truncation, for any K.
TEST(SkinningWeights, EveryVertexSumsToOneAndIsFinite) {
  const Rig rig = tube_rig(10);
  const SkinningSolver solver(rig.hierarchy.mesh);
  for (const int k : {1, 4, 0}) {
    const SkinningWeights w = solver.weights(rig.level, rig.hierarchy.mesh.vertices, k);
    const int primitives = control_primitive_count(rig.level.sphere_mesh);
    EXPECT_EQ(w.weights.cols(), k == 0 ? primitives : std::min(k, primitives));
    expect_partition_of_unity(w);
    EXPECT_GE(w.primitives.minCoeff(), -1);
    EXPECT_LT(w.primitives.maxCoeff(), primitives);
  }
}

// A vertex far inside the region a primitive owns must move rigidly with that primitive:
// diffusion only blends near region borders.
TEST(SkinningWeights, VertexDeepInsideARegionBelongsToItsPrimitive) {
  const Rig rig = tube_rig(6);
  const Vertices& vertices = rig.hierarchy.mesh.vertices;
  const std::vector<int> owner = closest_control_primitives(vertices, rig.level);
  // The vertex farthest (in space, a lower bound on the geodesic) from any other region.
  double deepest = -1;
  Eigen::Index deep_vertex = 0;
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
    double border = 1e30;
    for (Eigen::Index j = 0; j < vertices.rows(); ++j)
      if (owner[j] != owner[i]) border = std::min(border, (vertices.row(i) - vertices.row(j)).norm());
    if (border > deepest) deepest = border;
    if (border == deepest) deep_vertex = i;
  }
  const double spread = 0.02;
  const double diffusion_length = spread * bounding_box_diagonal(vertices);
  ASSERT_GT(deepest, 6 * diffusion_length) << "the shape has no deep region to test";
  const SkinningWeights w = SkinningSolver(rig.hierarchy.mesh, spread).weights(rig.level, vertices, 4);
  EXPECT_EQ(w.primitives(deep_vertex, 0), owner[deep_vertex]);
  EXPECT_GT(w.weights(deep_vertex, 0), 0.99);
}

// Units are the user's business: the same rig in millimetres or kilometres, or moved away
// from the origin, must get the same weights (spread is relative to the bbox diagonal).
TEST(SkinningWeights, ScaleAndTranslationDoNotChangeTheWeights) {
  const Rig rig = tube_rig(10);
  const SkinningWeights reference =
      SkinningSolver(rig.hierarchy.mesh).weights(rig.level, rig.hierarchy.mesh.vertices, 0);
  for (const auto& [scale, shift] : {std::pair{1000.0, Eigen::Vector3d(0, 0, 0)},
                                     std::pair{1.0, Eigen::Vector3d(50, -20, 300)},
                                     std::pair{1e-3, Eigen::Vector3d(1, 2, 3)}}) {
    const Rig moved = moved_rig(rig, scale, shift);
    const SkinningWeights w =
        SkinningSolver(moved.hierarchy.mesh).weights(moved.level, moved.hierarchy.mesh.vertices, 0);
    // Compare per (vertex, primitive), independent of how near-ties were ordered.
    for (Eigen::Index i = 0; i < w.weights.rows(); ++i) {
      for (Eigen::Index k = 0; k < w.weights.cols(); ++k) {
        double expected = 0;
        for (Eigen::Index m = 0; m < reference.weights.cols(); ++m)
          if (reference.primitives(i, m) == w.primitives(i, k)) expected = reference.weights(i, m);
        if (w.primitives(i, k) >= 0) ASSERT_NEAR(w.weights(i, k), expected, 1e-6) << i;
      }
    }
  }
}

// Blender's bone heat leaves separate parts unweighted without warning; here every part has
// its own primitives, every vertex gets weights, and a part is never driven by another's.
TEST(SkinningWeights, EveryVertexOfSeveralDisconnectedPartsGetsWeights) {
  const TriangleMesh parts = test::join(test::tube(3.0, 0.4, 25, 12),
                                        test::tube(2.0, 0.3, 20, 12, Eigen::Vector3d(0, 3, 0)));
  const CollapseHierarchy hierarchy = test::whole_hierarchy(parts);
  const SphereMeshLevel level = extract_level(hierarchy, std::max(hierarchy.min_spheres(), 8));
  const SkinningWeights w = skinning_weights(hierarchy.mesh, level, 4);
  expect_partition_of_unity(w);
  // Which part a primitive belongs to: the part of any vertex it owns.
  const std::vector<int> owner = closest_control_primitives(hierarchy.mesh.vertices, level);
  const auto part_of_vertex = [&](Eigen::Index i) { return hierarchy.mesh.vertices(i, 1) > 1.5 ? 1 : 0; };
  std::vector<int> part_of_primitive(control_primitive_count(level.sphere_mesh), -1);
  for (Eigen::Index i = 0; i < hierarchy.mesh.vertices.rows(); ++i)
    part_of_primitive[owner[i]] = part_of_vertex(i);
  for (Eigen::Index i = 0; i < w.weights.rows(); ++i) {
    for (Eigen::Index k = 0; k < w.weights.cols(); ++k) {
      if (w.weights(i, k) == 0) continue;
      EXPECT_EQ(part_of_primitive[w.primitives(i, k)], part_of_vertex(i)) << "vertex " << i;
    }
  }
}

// One factorisation serves every level: switching level changes the weights' shape and the
// primitives they name, with no new solver.
TEST(SkinningWeights, OneSolverServesEveryLevel) {
  const Rig rig = tube_rig(10);
  const SkinningSolver solver(rig.hierarchy.mesh);
  for (const int spheres : {4, 10, 30}) {
    const SphereMeshLevel level = extract_level(rig.hierarchy, spheres);
    const SkinningWeights w = solver.weights(level, rig.hierarchy.mesh.vertices, 0);
    EXPECT_EQ(w.weights.cols(), control_primitive_count(level.sphere_mesh));
    expect_partition_of_unity(w);
  }
}

// Bad parameters and mismatched arrays are reported, not read past.
TEST(SkinningWeights, RejectsBadInput) {
  const Rig rig = tube_rig(10);
  EXPECT_THROW(SkinningSolver(rig.hierarchy.mesh, 0.0), InputError);
  EXPECT_THROW(SkinningSolver(rig.hierarchy.mesh, std::nan("")), InputError);
  EXPECT_THROW(SkinningSolver(TriangleMesh{}), InputError);
  const SkinningSolver solver(rig.hierarchy.mesh);
  EXPECT_THROW(solver.weights(rig.level, rig.hierarchy.mesh.vertices, -1), InputError);
  EXPECT_THROW(solver.weights(rig.level, Vertices::Zero(4, 3), 4), InputError);
  SphereMeshLevel broken = rig.level;
  broken.vertex_sphere[0] = 1000;
  EXPECT_THROW(solver.weights(broken, rig.hierarchy.mesh.vertices, 4), InputError);
}

// A vertex no triangle uses has no row in the Laplacian: adding the mass through the matrix's
// diagonal view wrote before its storage (a heap overflow) instead of failing or coping.
TEST(SkinningWeights, UnreferencedVertexIsHeldByItsClosestPrimitive) {
  const Rig rig = tube_rig(10);
  expect_extra_vertices_held_rigidly(rig, with_extra_vertices(rig, {{3.0, 0.0, 0.0}}, {}));
}

// prepare_mesh keeps zero-area triangles; the Laplacian leaves them out, so vertices of slivers
// only have no row either (the same overflow).
TEST(SkinningWeights, VerticesOfASliverOnlyAreHeldByTheirClosestPrimitive) {
  const Rig rig = tube_rig(10);
  const Eigen::Index n = rig.hierarchy.mesh.vertices.rows();
  const Eigen::Vector3d corner = rig.hierarchy.mesh.vertices.row(0).transpose();
  const GrownRig grown = with_extra_vertices(
      rig, {corner + Eigen::Vector3d(0.5, 0, 0), corner + Eigen::Vector3d(1.0, 0, 0)},
      {{0, static_cast<int>(n), static_cast<int>(n + 1)}});
  expect_extra_vertices_held_rigidly(rig, grown);
}

// Four collinear points under two zero-area triangles approximate fine, and the add-on's
// build_rig then crashed in the solver (no Laplacian entry at all): every level must rig, each
// vertex held by its closest primitive alone.
TEST(SkinningWeights, CollinearMeshRigsEveryLevelRigidly) {
  TriangleMesh line;
  line.vertices.resize(4, 3);
  line.vertices << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0;
  line.triangles.resize(2, 3);
  line.triangles << 0, 1, 2, 1, 2, 3;
  const CollapseHierarchy hierarchy = test::whole_hierarchy(line);
  const SkinningSolver solver(hierarchy.mesh);
  for (int spheres = hierarchy.min_spheres(); spheres <= hierarchy.leaf_count; ++spheres) {
    const SphereMeshLevel level = extract_level(hierarchy, spheres);
    const SkinningWeights w = solver.weights(level, hierarchy.mesh.vertices, 4);
    const std::vector<int> closest = closest_control_primitives(hierarchy.mesh.vertices, level);
    for (Eigen::Index i = 0; i < 4; ++i) {
      EXPECT_EQ(w.primitives(i, 0), closest[i]) << spheres << " spheres, vertex " << i;
      EXPECT_EQ(w.weights(i, 0), 1.0) << spheres << " spheres, vertex " << i;
    }
  }
}

// A mesh of one point has no diffusion length (lambda infinite), and a mesh beyond 1e77 has
// triangle areas that overflow: both gave NaN weights (or a crash) instead of an error.
TEST(SkinningWeights, RejectsMeshesTooSmallOrLargeForDoubles) {
  TriangleMesh point;
  point.vertices = Vertices::Ones(3, 3);
  point.triangles.resize(1, 3);
  point.triangles << 0, 1, 2;
  EXPECT_NE(test::input_error_message([&] { SkinningSolver solver(point); })
                .find("too small or too large for double precision (bounding-box diagonal 0)"),
            std::string::npos);
  TriangleMesh huge = tube_rig(10).hierarchy.mesh;
  huge.vertices *= 1e150;
  EXPECT_NE(test::input_error_message([&] { SkinningSolver solver(huge); })
                .find("too small or too large for double precision"),
            std::string::npos);
}

// A level's simplices index the spheres the distance code reads: an index out of range is
// named, and solve_indicators refuses a negative column count before it allocates.
TEST(SkinningWeights, RejectsLevelSimplicesOutsideTheSpheresAndNegativeColumnCounts) {
  const Rig rig = tube_rig(10);
  const SkinningSolver solver(rig.hierarchy.mesh);
  SphereMeshLevel broken = rig.level;
  broken.sphere_mesh.edges.resize(1, 2);
  broken.sphere_mesh.edges << 0, 12;
  EXPECT_EQ(test::input_error_message([&] { solver.weights(broken, rig.hierarchy.mesh.vertices); }),
            "edge 0 refers to sphere 12 but there are 10");
  const std::vector<int> closest(rig.hierarchy.mesh.vertices.rows(), 0);
  EXPECT_EQ(test::input_error_message([&] { solver.solve_indicators(closest, -1); }),
            "skinning: primitive_count must be >= 0, got -1");
}
