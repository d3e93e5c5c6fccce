// refine_level_spheres: the optional last fit of an extracted level against its input.
#include <gtest/gtest.h>

#include <vector>

#include "closed_form_shapes.h"
#include "spheremesh/approximation_error.h"
#include "spheremesh/errors.h"
#include "spheremesh/level_refinement.h"

namespace spheremesh {
namespace {

const ErrorSampling kSampling{20000, 64};

// One sphere, off centre and too small, against a unit icosphere whose vertices all lie on the
// unit sphere: the known answer is the unit sphere itself (objective 0), which the
// proximity pull only slows down. The measured error must fall with it.
TEST(LevelRefinement, OneSphereMovesOntoTheSphereItApproximates) {
  const TriangleMesh input = test_shapes::icosphere(3, 1.0);
  SphereMesh one;
  one.spheres.resize(1, 4);
  one.spheres << 0.1, -0.05, 0.0, 0.7;
  one.edges.resize(0, 2);
  one.triangles.resize(0, 3);
  const std::vector<int> vertex_sphere(input.vertices.rows(), 0);
  const ApproximationError before = measure_error(input, one, kSampling);
  LevelRefinementOptions options;
  options.iterations = 20;
  SphereMesh refined = one;
  const double value = refine_level_spheres(input, vertex_sphere, refined, options);
  EXPECT_LT(value, 1e-8);
  EXPECT_LT(refined.spheres.row(0).head<3>().norm(), 1e-3);
  EXPECT_NEAR(refined.spheres(0, 3), 1.0, 1e-3);
  const ApproximationError after = measure_error(input, refined, kSampling);
  EXPECT_LT(after.hausdorff, 0.1 * before.hausdorff);
  EXPECT_LT(after.mean_input_to_approximation, 0.1 * before.mean_input_to_approximation);
}

// A hollow shell of slabs inside the unit sphere (regions: each input vertex to its nearest
// shell sphere). Each step is kept only if it lowers the objective, so the result is never worse
// than the start, whatever the number of steps, and the same call gives the same bits.
TEST(LevelRefinement, NeverRaisesTheObjectiveAndIsDeterministic) {
  const TriangleMesh input = test_shapes::icosphere(3, 1.0);
  const SphereMesh shell = test_shapes::hollow_shell(0.85, 0.05);
  std::vector<int> vertex_sphere(input.vertices.rows());
  for (Eigen::Index i = 0; i < input.vertices.rows(); ++i) {
    Eigen::Index nearest;
    (shell.spheres.leftCols<3>().rowwise() - input.vertices.row(i)).rowwise().squaredNorm().minCoeff(&nearest);
    vertex_sphere[i] = static_cast<int>(nearest);
  }
  LevelRefinementOptions none;
  none.iterations = 0;
  SphereMesh start = shell;
  const double initial = refine_level_spheres(input, vertex_sphere, start, none);
  EXPECT_TRUE(start.spheres == shell.spheres) << "0 iterations change nothing";
  double previous = initial;
  for (int iterations : {1, 3, 6}) {
    LevelRefinementOptions options;
    options.iterations = iterations;
    SphereMesh refined = shell, again = shell;
    const double value = refine_level_spheres(input, vertex_sphere, refined, options);
    EXPECT_LE(value, previous);
    previous = value;
    refine_level_spheres(input, vertex_sphere, again, options);
    EXPECT_TRUE(again.spheres == refined.spheres);
    EXPECT_TRUE(refined.triangles == shell.triangles);
    EXPECT_GE(refined.spheres.col(3).minCoeff(), 0.0);
  }
  EXPECT_LT(previous, 0.5 * initial);
  const ApproximationError before = measure_error(input, shell, kSampling);
  SphereMesh refined = shell;
  refine_level_spheres(input, vertex_sphere, refined);
  const ApproximationError after = measure_error(input, refined, kSampling);
  EXPECT_LT(after.mean_input_to_approximation, before.mean_input_to_approximation);
}

TEST(LevelRefinement, RejectsMismatchedRegions) {
  const TriangleMesh input = test_shapes::icosphere(1, 1.0);
  SphereMesh shell = test_shapes::hollow_shell(0.85, 0.05);
  EXPECT_THROW(refine_level_spheres(input, std::vector<int>(3, 0), shell), InputError);
  EXPECT_THROW(refine_level_spheres(input, std::vector<int>(input.vertices.rows(), 99), shell), InputError);
}

}  // namespace
}  // namespace spheremesh
