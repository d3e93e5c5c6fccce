// Deformation by sphere transforms (docs/skinning.md, Deformation): primitive transforms and
// linear blend skinning.
#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/Geometry>

#include "input_error_message.h"
#include "skinning_test_shapes.h"
#include "spheremesh/deformation.h"
#include "spheremesh/errors.h"

using namespace spheremesh;

namespace {

struct Rig {
  CollapseHierarchy hierarchy;
  SphereMeshLevel level;
  SkinningWeights weights;
};

Rig tube_rig(int spheres) {
  Rig rig{test::whole_hierarchy(test::tube(6.0, 0.5, 50, 16)), {}, {}};
  rig.level = extract_level(rig.hierarchy, spheres);
  rig.weights = skinning_weights(rig.hierarchy.mesh, rig.level, 4);
  return rig;
}

Vertices deform(const Rig& rig, const SphereTransforms& transforms) {
  return blend_skin(rig.hierarchy.mesh.vertices, rig.weights,
                    primitive_transforms(rig.level.sphere_mesh, transforms));
}

}  // namespace

// A rig at rest must not move the mesh: every primitive transform is the identity, whatever
// the edge and triangle constructions do.
TEST(Deformation, IdentityTransformsLeaveTheMeshUnchanged) {
  const Rig rig = tube_rig(10);
  const int spheres = static_cast<int>(rig.level.sphere_mesh.spheres.rows());
  const Vertices deformed = deform(rig, SphereTransforms::identity(spheres));
  EXPECT_LT((deformed - rig.hierarchy.mesh.vertices).cwiseAbs().maxCoeff(), 1e-12);
}

// Moving every sphere by one rigid motion moves the whole mesh rigidly: edges (bones) and
// triangles (similarity fits) must reproduce the motion exactly, or a rig turned as a whole
// would wobble.
TEST(Deformation, CommonRigidMotionMovesTheMeshRigidly) {
  const Rig rig = tube_rig(10);
  const int spheres = static_cast<int>(rig.level.sphere_mesh.spheres.rows());
  const Eigen::Quaterniond rotation(Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -1, 2).normalized()));
  const Eigen::Vector3d shift(0.5, 1.0, -2.0);
  SphereTransforms transforms = SphereTransforms::identity(spheres);
  for (int s = 0; s < spheres; ++s) {
    const Eigen::Vector3d centre = rig.level.sphere_mesh.spheres.row(s).head<3>().transpose();
    transforms.translations.row(s) = (rotation * centre + shift - centre).transpose();
    transforms.rotations.row(s) << rotation.w(), rotation.x(), rotation.y(), rotation.z();
  }
  const Vertices deformed = deform(rig, transforms);
  const Vertices expected =
      ((rig.hierarchy.mesh.vertices * rotation.toRotationMatrix().transpose()).rowwise() +
       shift.transpose()).eval();
  EXPECT_LT((deformed - expected).cwiseAbs().maxCoeff(), 1e-9);
}

// Translating one sphere must drag the vertices of its region with it and leave distant
// vertices alone: the rig's controls are local.
TEST(Deformation, TranslatingOneSphereMovesItsRegionOnly) {
  const Rig rig = tube_rig(10);
  const int spheres = static_cast<int>(rig.level.sphere_mesh.spheres.rows());
  const Vertices& rest = rig.hierarchy.mesh.vertices;
  // The sphere whose own primitive is strongest at the most vertices (a joint or cap zone).
  std::vector<int> owned(spheres, 0);
  for (Eigen::Index i = 0; i < rest.rows(); ++i)
    if (rig.weights.primitives(i, 0) < spheres && rig.weights.weights(i, 0) > 0.5)
      ++owned[rig.weights.primitives(i, 0)];
  const int moved_sphere = static_cast<int>(std::max_element(owned.begin(), owned.end()) - owned.begin());
  const Eigen::Vector3d shift(0, 0, 0.3);
  SphereTransforms transforms = SphereTransforms::identity(spheres);
  transforms.translations.row(moved_sphere) = shift.transpose();
  const Vertices deformed = deform(rig, transforms);

  const Eigen::Vector3d centre = rig.level.sphere_mesh.spheres.row(moved_sphere).head<3>().transpose();
  const double bbd = bounding_box_diagonal(rest);
  double region_displacement = 0;
  int region_size = 0, stayed = 0;
  for (Eigen::Index i = 0; i < rest.rows(); ++i) {
    const double displacement = (deformed.row(i) - rest.row(i)).norm();
    if (rig.weights.primitives(i, 0) == moved_sphere) {
      region_displacement += displacement;
      ++region_size;
    }
    if ((rest.row(i).transpose() - centre).norm() > 0.6 * bbd) {
      EXPECT_LT(displacement, 1e-6 * bbd) << i;
      ++stayed;
    }
  }
  ASSERT_GT(region_size, 0);
  EXPECT_GT(region_displacement / region_size, 0.5 * shift.norm());
  EXPECT_GT(stayed, 0);
}

// Mismatched transforms are reported rather than read past.
TEST(Deformation, RejectsMismatchedTransforms) {
  const Rig rig = tube_rig(10);
  const int spheres = static_cast<int>(rig.level.sphere_mesh.spheres.rows());
  EXPECT_THROW(primitive_transforms(rig.level.sphere_mesh, SphereTransforms::identity(spheres + 1)),
               InputError);
  SphereTransforms zero_scale = SphereTransforms::identity(spheres);
  zero_scale.scales[0] = 0;
  EXPECT_THROW(primitive_transforms(rig.level.sphere_mesh, zero_scale), InputError);
  const PrimitiveTransforms transforms =
      primitive_transforms(rig.level.sphere_mesh, SphereTransforms::identity(spheres));
  EXPECT_THROW(blend_skin(Vertices::Zero(3, 3), rig.weights, transforms), InputError);
}

// Edges and triangles index the spheres' transforms: an index out of range read (and wrote
// into Blender) whatever lay beyond the arrays, or crashed, instead of being named.
TEST(Deformation, RejectsSimplicesOutsideTheSpheres) {
  SphereMesh sphere_mesh;
  sphere_mesh.spheres.setZero(2, 4);
  sphere_mesh.spheres(1, 0) = 1.0;
  const SphereTransforms transforms = SphereTransforms::identity(2);
  sphere_mesh.edges.resize(1, 2);
  sphere_mesh.edges << 0, 7;
  EXPECT_EQ(test::input_error_message([&] { primitive_transforms(sphere_mesh, transforms); }),
            "edge 0 refers to sphere 7 but there are 2");
  sphere_mesh.edges.resize(0, 2);
  sphere_mesh.triangles.resize(1, 3);
  sphere_mesh.triangles << 0, 1, -100000000;
  EXPECT_EQ(test::input_error_message([&] { primitive_transforms(sphere_mesh, transforms); }),
            "triangle 0 refers to sphere -100000000 but there are 2");
}

// A refit can pull a triangle's three spheres onto one point; Umeyama then divides by zero and
// gave NaN, which blend_skin spread to every vertex the triangle weighs. It moves as a sphere.
TEST(Deformation, TriangleOfCoincidentSpheresMovesLikeASphere) {
  SphereMesh sphere_mesh;
  sphere_mesh.spheres.setZero(3, 4);
  sphere_mesh.spheres.leftCols<3>().rowwise() = Eigen::RowVector3d(1, 2, 3);
  sphere_mesh.triangles.resize(1, 3);
  sphere_mesh.triangles << 0, 1, 2;
  const Eigen::Quaterniond rotation(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0, 1, 1).normalized()));
  SphereTransforms transforms = SphereTransforms::identity(3);
  transforms.translations.rowwise() = Eigen::RowVector3d(0.5, -1, 2);
  transforms.rotations.rowwise() = Eigen::RowVector4d(rotation.w(), rotation.x(), rotation.y(), rotation.z());
  transforms.scales.setConstant(1.5);
  const PrimitiveTransforms result = primitive_transforms(sphere_mesh, transforms);
  ASSERT_TRUE(result.allFinite());
  EXPECT_LT((result.row(3) - result.row(0)).cwiseAbs().maxCoeff(), 1e-12);
}
