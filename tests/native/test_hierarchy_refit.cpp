// Refit of a recorded hierarchy to new positions of the same mesh (docs/skinning.md, Refit).
#include <gtest/gtest.h>

#include <utility>

#include <Eigen/Geometry>

#include "input_error_message.h"
#include "skinning_test_shapes.h"
#include "spheremesh/errors.h"
#include "spheremesh/hierarchy_refit.h"

using namespace spheremesh;

namespace {

Vertices transformed(const Vertices& vertices, const Eigen::Matrix3d& rotation,
                     const Eigen::Vector3d& translation) {
  return ((vertices * rotation.transpose()).rowwise() + translation.transpose()).eval();
}

}  // namespace

// The refit must be the decimation's own arithmetic replayed: on the undeformed mesh it gives
// the recorded spheres bit for bit, or every level switch would drift the rig.
TEST(HierarchyRefit, UndeformedMeshReproducesEverySphereExactly) {
  const CollapseHierarchy original = test::whole_hierarchy(test::tube(4.0, 0.4, 30, 16));
  CollapseHierarchy refitted = original;
  refit_hierarchy(refitted, original.mesh.vertices);
  ASSERT_EQ(refitted.node_spheres.rows(), original.node_spheres.rows());
  EXPECT_TRUE(refitted.node_spheres == original.node_spheres);
}

// The hierarchy's mesh takes the new positions; refitting to the mesh's own vertices (the same
// array) changes nothing.
TEST(HierarchyRefit, MeshTakesTheNewPositionsAndItsOwnAreANoOp) {
  const CollapseHierarchy original = test::whole_hierarchy(test::tube(4.0, 0.4, 30, 16));
  CollapseHierarchy refitted = original;
  const Vertices moved = transformed(original.mesh.vertices, Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 2, 3));
  refit_hierarchy(refitted, moved);
  EXPECT_TRUE(refitted.mesh.vertices == moved);
  HierarchyRefitter refitter;
  refitter.refit(refitted, refitted.mesh.vertices);
  EXPECT_TRUE(refitted.mesh.vertices == moved);
  CollapseHierarchy once_more = original;
  refit_hierarchy(once_more, moved);
  EXPECT_TRUE(refitted.node_spheres == once_more.node_spheres);
}

// A translation of the whole mesh is a change of frame: every sphere must follow it (the
// stored normalisation is a similarity, so quadrics and widths are equivariant; the widths
// are floats, hence a tolerance of float precision rather than of double).
TEST(HierarchyRefit, TranslationMovesEverySphere) {
  const CollapseHierarchy original = test::whole_hierarchy(test::tube(4.0, 0.4, 30, 16));
  const Eigen::Vector3d shift(10.0, -3.0, 7.5);
  const double bbd = bounding_box_diagonal(original.mesh.vertices);
  CollapseHierarchy refitted = original;
  refit_hierarchy(refitted, transformed(original.mesh.vertices, Eigen::Matrix3d::Identity(), shift));
  for (int node = 0; node < original.node_count(); ++node) {
    const Eigen::Vector4d expected = original.node_spheres.row(node).transpose() +
                                     Eigen::Vector4d(shift.x(), shift.y(), shift.z(), 0.0);
    EXPECT_LT((refitted.node_spheres.row(node).transpose() - expected).norm(), 1e-6 * bbd) << node;
  }
}

// A rotation moves every sphere with it. The directional-width bound (docs/design.md) is measured
// along a fixed set of 33 directions, so it is not rotation-invariant: a node whose radius sits
// on that bound (the coarsest nodes of a tube) gets a slightly different bound after rotating,
// and its sphere slides with it. Every other node must follow the motion to round-off.
TEST(HierarchyRefit, RigidMotionMovesEverySphere) {
  const CollapseHierarchy original = test::whole_hierarchy(test::tube(4.0, 0.4, 30, 16));
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d shift(1.0, 2.0, -1.0);
  CollapseHierarchy refitted = original;
  refit_hierarchy(refitted, transformed(original.mesh.vertices, rotation, shift));
  const double bbd = bounding_box_diagonal(original.mesh.vertices);
  int exact = 0;
  for (int node = 0; node < original.node_count(); ++node) {
    const Eigen::Vector3d expected =
        rotation * original.node_spheres.row(node).head<3>().transpose() + shift;
    const double centre_error =
        (refitted.node_spheres.row(node).head<3>().transpose() - expected).norm();
    const double radius_error = std::abs(refitted.node_spheres(node, 3) - original.node_spheres(node, 3));
    EXPECT_LT(centre_error, 0.05 * bbd) << node;
    EXPECT_LT(radius_error, 0.05 * bbd) << node;
    if (centre_error < 1e-9 * bbd && radius_error < 1e-9 * bbd) ++exact;
  }
  EXPECT_GT(exact, 0.9 * original.node_count());
}

// Bending one limb must leave the rest of the rig where it was: spheres of regions far from
// the bend keep their exact values, spheres of the bent limb follow it.
TEST(HierarchyRefit, BendingOneLimbMovesOnlyThatLimbsSpheres) {
  const double length = 6.0;
  const CollapseHierarchy original = test::whole_hierarchy(test::tube(length, 0.4, 60, 16));
  const SphereMeshLevel level = extract_level(original, 12);
  // Bend everything beyond x = 4 by 40 degrees about the z axis through (4, 0, 0).
  const double joint = 4.0;
  const Eigen::Matrix3d bend = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Vertices bent = original.mesh.vertices;
  for (Eigen::Index i = 0; i < bent.rows(); ++i) {
    if (bent(i, 0) <= joint) continue;
    const Eigen::Vector3d offset = bent.row(i).transpose() - Eigen::Vector3d(joint, 0, 0);
    bent.row(i) = (Eigen::Vector3d(joint, 0, 0) + bend * offset).transpose();
  }
  CollapseHierarchy refitted = original;
  refit_hierarchy(refitted, bent);

  // Per sphere of the level: the x range of its region (rest pose).
  const int spheres = static_cast<int>(level.sphere_node.size());
  Eigen::VectorXd low = Eigen::VectorXd::Constant(spheres, 1e30), high = -low;
  for (Eigen::Index i = 0; i < original.mesh.vertices.rows(); ++i) {
    const int s = level.vertex_sphere[i];
    low[s] = std::min(low[s], original.mesh.vertices(i, 0));
    high[s] = std::max(high[s], original.mesh.vertices(i, 0));
  }
  int unchanged = 0, moved = 0;
  for (int s = 0; s < spheres; ++s) {
    const int node = level.sphere_node[s];
    const double shift = (refitted.node_spheres.row(node) - original.node_spheres.row(node)).norm();
    if (high[s] < joint - 0.5) {  // a ring of cells away from every moved vertex
      EXPECT_EQ(shift, 0.0) << "sphere " << s << " far from the bend moved";
      ++unchanged;
    } else if (low[s] > joint) {  // every vertex of the region turned
      EXPECT_GT(shift, 0.05) << "sphere " << s << " on the bent limb stayed";
      ++moved;
    }
  }
  EXPECT_GT(unchanged, 2);
  EXPECT_GT(moved, 0);
}

// The caller's array must match the hierarchy's mesh; a mismatch is reported, not read past.
TEST(HierarchyRefit, RejectsWrongVertexCountAndNonFiniteCoordinates) {
  CollapseHierarchy hierarchy = test::whole_hierarchy(test::tube(2.0, 0.4, 10, 8));
  const Spheres before = hierarchy.node_spheres;
  EXPECT_THROW(refit_hierarchy(hierarchy, Vertices::Zero(3, 3)), InputError);
  Vertices bad = hierarchy.mesh.vertices;
  bad(0, 1) = std::nan("");
  EXPECT_THROW(refit_hierarchy(hierarchy, bad), InputError);
  EXPECT_TRUE(hierarchy.node_spheres == before);
}

// A vertex a million diagonals away is not a deformation of the mesh, and the quadrics of the
// hierarchy's frame would overflow: refused, with the hierarchy untouched. A shift of a thousand
// diagonals is a deformation like any other.
TEST(HierarchyRefit, RejectsAVertexAMillionDiagonalsAway) {
  CollapseHierarchy hierarchy = test::whole_hierarchy(test::tube(2.0, 0.4, 10, 8));
  const Spheres before = hierarchy.node_spheres;
  const double diagonal = hierarchy.normalization.scale;
  Vertices far = hierarchy.mesh.vertices;
  far(3, 0) += 2e6 * diagonal;
  EXPECT_EQ(test::input_error_message([&] { refit_hierarchy(hierarchy, far); }),
            "refit: a vertex lies more than 1000000 bounding-box diagonals from the mesh the hierarchy was built on");
  EXPECT_TRUE(hierarchy.node_spheres == before);
  Vertices shifted = hierarchy.mesh.vertices;
  shifted.col(0).array() += 1e3 * diagonal;
  refit_hierarchy(hierarchy, shifted);
  EXPECT_TRUE(hierarchy.node_spheres.allFinite());
}

// A refitter's cached plan and buffers travel with it: a copy of one that has refitted gives
// the same spheres as a fresh refit, a copy of one that has not too, and a refitter moved from
// starts afresh instead of failing.
TEST(HierarchyRefit, RefittersCopiedAndMovedFromRefitAlike) {
  const CollapseHierarchy original = test::whole_hierarchy(test::tube(4.0, 0.4, 30, 16));
  const Vertices moved = transformed(original.mesh.vertices,
                                     Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                                     Eigen::Vector3d(0.5, 0.0, -1.0));
  CollapseHierarchy expected = original;
  refit_hierarchy(expected, moved);

  HierarchyRefitter used;
  CollapseHierarchy scratch = original;
  used.refit(scratch, original.mesh.vertices);
  HierarchyRefitter copied(used), assigned;
  assigned = used;
  HierarchyRefitter fresh_copy{HierarchyRefitter()};
  HierarchyRefitter taken(std::move(used));
  HierarchyRefitter* refitters[] = {&copied, &assigned, &fresh_copy, &taken, &used};
  for (HierarchyRefitter* refitter : refitters) {
    CollapseHierarchy refitted = original;
    refitter->refit(refitted, moved);
    EXPECT_TRUE(refitted.node_spheres == expected.node_spheres);
    EXPECT_TRUE(refitted.mesh.vertices == moved);
  }
}
