// The engine computes in a centred, unit-diagonal frame: the same mesh moved 1e5 diagonals away
// or scaled by 1e-3 or 1e3 gives the same sphere-mesh (connectivity exactly, geometry in
// proportion), errors within 1% in % of the diagonal, and the same skinning weights.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "spheremesh/approximation.h"
#include "spheremesh/approximation_error.h"
#include "spheremesh/level_refinement.h"
#include "spheremesh/mesh_io.h"
#include "spheremesh/skinning_weights.h"

namespace {

using namespace spheremesh;

struct Result {
  SphereMesh sphere_mesh;
  std::vector<int> vertex_sphere;
  ApproximationError error;
  SkinningWeights weights;
};

Result approximate_and_measure(const TriangleMesh& mesh) {
  Approximation approximation = approximate(mesh, 45, DecimationOptions{});
  refine_level_spheres(approximation.prepared.mesh, approximation.level.vertex_sphere,
                       approximation.level.sphere_mesh, LevelRefinementOptions{});
  ErrorSampling sampling;
  sampling.samples = 20000;
  Result result{approximation.level.sphere_mesh, approximation.level.vertex_sphere,
                measure_error(approximation.prepared.mesh, approximation.level.sphere_mesh, sampling), {}};
  result.weights = skinning_weights(approximation.prepared.mesh, approximation.level);
  return result;
}

std::set<std::vector<int>> simplices(const SphereMesh& sphere_mesh) {
  std::set<std::vector<int>> all;
  for (Eigen::Index e = 0; e < sphere_mesh.edges.rows(); ++e)
    all.insert({sphere_mesh.edges(e, 0), sphere_mesh.edges(e, 1)});
  for (Eigen::Index t = 0; t < sphere_mesh.triangles.rows(); ++t)
    all.insert({sphere_mesh.triangles(t, 0), sphere_mesh.triangles(t, 1), sphere_mesh.triangles(t, 2)});
  return all;
}

struct Similarity {
  const char* name;
  double scale;
  double shift_in_diagonals;
};

class FrameInvariance : public testing::TestWithParam<Similarity> {};

TEST_P(FrameInvariance, SameSphereMeshErrorsAndWeights) {
  static const TriangleMesh original = read_mesh(SPHEREMESH_SOURCE_DIR "/data/elephant.off");
  static const Result reference = approximate_and_measure(original);
  const Similarity similarity = GetParam();
  const double diagonal = (original.vertices.colwise().maxCoeff() - original.vertices.colwise().minCoeff()).norm();
  const Eigen::RowVector3d shift =
      similarity.shift_in_diagonals * similarity.scale * diagonal * Eigen::RowVector3d(1.0, 0.7, 0.3);
  TriangleMesh moved = original;
  moved.vertices = (original.vertices * similarity.scale).rowwise() + shift;
  const Result result = approximate_and_measure(moved);

  ASSERT_EQ(result.sphere_mesh.spheres.rows(), reference.sphere_mesh.spheres.rows());
  EXPECT_EQ(simplices(result.sphere_mesh), simplices(reference.sphere_mesh));
  EXPECT_EQ(result.vertex_sphere, reference.vertex_sphere);
  const double percent = 100.0 / result.error.bounding_box_diagonal, reference_percent = 100.0 / reference.error.bounding_box_diagonal;
  for (const auto& [figure, reference_figure] :
       {std::pair{result.error.hausdorff, reference.error.hausdorff},
        {result.error.mean_input_to_approximation, reference.error.mean_input_to_approximation},
        {result.error.mean_approximation_to_input, reference.error.mean_approximation_to_input}})
    EXPECT_NEAR(figure * percent, reference_figure * reference_percent, 0.01 * reference_figure * reference_percent);
  // Radii and centres in proportion, relative to the diagonal.
  const Eigen::MatrixXd back =
      (result.sphere_mesh.spheres.leftCols<3>().rowwise() - shift) / similarity.scale;
  EXPECT_LT((back - reference.sphere_mesh.spheres.leftCols<3>()).cwiseAbs().maxCoeff(), 1e-3 * diagonal);
  EXPECT_LT((result.sphere_mesh.spheres.col(3) / similarity.scale - reference.sphere_mesh.spheres.col(3))
                .cwiseAbs().maxCoeff(), 1e-3 * diagonal);
  ASSERT_EQ(result.weights.primitives, reference.weights.primitives);
  EXPECT_LT((result.weights.weights - reference.weights.weights).cwiseAbs().maxCoeff(), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Elephant, FrameInvariance,
                         testing::Values(Similarity{"Shifted1e5Diagonals", 1.0, 1e5},
                                         Similarity{"ScaledBy1eMinus3", 1e-3, 0.0},
                                         Similarity{"ScaledBy1e3", 1e3, 0.0},
                                         Similarity{"ScaledBy1e3AndShifted1e5Diagonals", 1e3, 1e5}),
                         [](const testing::TestParamInfo<Similarity>& info) { return info.param.name; });

}  // namespace
