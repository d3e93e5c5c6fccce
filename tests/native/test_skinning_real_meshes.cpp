// The rig on real meshes of docs/data.md at the sphere counts of the paper's Table 1:
// skinning weights well formed on every vertex, and refit of the undeformed mesh exact.
// Skipped when the mesh cache is absent (tools/fetch_meshes.py fills it).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mesh_fixtures.h"
#include "spheremesh/decimation.h"
#include "spheremesh/hierarchy_refit.h"
#include "spheremesh/mesh_io.h"
#include "spheremesh/mesh_preparation.h"
#include "spheremesh/skinning_weights.h"

using namespace spheremesh;

namespace {

struct PaperModel {
  const char* file;
  int spheres;
};

const PaperModel kPaperModels[] = {{"elephant.off", 45}, {"elk.off", 45}, {"hand.off", 70}};

class RealMeshRig : public ::testing::TestWithParam<PaperModel> {
 protected:
  void SetUp() override {
    const std::string path = fixtures::real_mesh(GetParam().file);
    if (path.empty()) GTEST_SKIP() << GetParam().file << " not in the mesh cache (run tools/fetch_meshes.py)";
    mesh_ = prepare_mesh(read_mesh(path)).mesh;
    hierarchy_ = build_hierarchy(mesh_, DecimationOptions{});
    level_ = extract_level(hierarchy_, GetParam().spheres);
  }
  TriangleMesh mesh_;
  CollapseHierarchy hierarchy_;
  SphereMeshLevel level_;
};

std::string model_name(const ::testing::TestParamInfo<PaperModel>& info) {
  const std::string file = info.param.file;
  return file.substr(0, file.find('.'));
}

}  // namespace

// The diffusion itself, before any truncation or renormalisation: because L * 1 = 0 the full
// weight fields of a level sum to 1 at every vertex. On a real mesh (uneven triangles, obtuse
// angles, sharp features) this checks the factor and the blocked solve to round-off.
TEST_P(RealMeshRig, FullWeightFieldsSumToOneBeforeRenormalising) {
  const SkinningSolver solver(mesh_);
  const std::vector<int> closest = closest_control_primitives(mesh_.vertices, level_);
  const Eigen::MatrixXd fields =
      solver.solve_indicators(closest, control_primitive_count(level_.sphere_mesh));
  ASSERT_TRUE(fields.allFinite());
  const Eigen::VectorXd sums = fields.rowwise().sum();
  EXPECT_LT((sums.array() - 1.0).abs().maxCoeff(), 1e-9);
}

// What the add-on and game engines receive: every vertex weighted (no vertex left out, as
// Blender's bone heat does on separate parts), weights finite, >= 0, summing to 1.
TEST_P(RealMeshRig, EveryVertexHasFiniteWeightsSummingToOne) {
  const SkinningSolver solver(mesh_);
  for (const int max_influences : {4, 0}) {
    const SkinningWeights w = solver.weights(level_, mesh_.vertices, max_influences);
    ASSERT_EQ(w.weights.rows(), mesh_.vertices.rows());
    ASSERT_TRUE(w.weights.allFinite()) << "K = " << max_influences;
    EXPECT_GE(w.weights.minCoeff(), 0.0) << "K = " << max_influences;
    const Eigen::VectorXd sums = w.weights.rowwise().sum();
    EXPECT_LT((sums.array() - 1.0).abs().maxCoeff(), 1e-9) << "K = " << max_influences;
    EXPECT_TRUE((w.primitives.col(0).array() >= 0).all()) << "a vertex without influence";
  }
}

// A refit on the positions the hierarchy was built from must give back the paper-count level
// bit for bit (spheres, and so the same edges, triangles and regions), or every deform /
// refit / switch cycle of a session would drift the rig.
TEST_P(RealMeshRig, RefitOfTheUndeformedMeshReproducesTheLevelExactly) {
  CollapseHierarchy refitted = hierarchy_;
  refit_hierarchy(refitted, mesh_.vertices);
  EXPECT_TRUE(refitted.node_spheres == hierarchy_.node_spheres);
  const SphereMeshLevel again = extract_level(refitted, GetParam().spheres);
  EXPECT_TRUE(again.sphere_mesh.spheres == level_.sphere_mesh.spheres);
  EXPECT_TRUE(again.sphere_mesh.edges == level_.sphere_mesh.edges);
  EXPECT_TRUE(again.sphere_mesh.triangles == level_.sphere_mesh.triangles);
  EXPECT_EQ(again.vertex_sphere, level_.vertex_sphere);
}

INSTANTIATE_TEST_SUITE_P(PaperCounts, RealMeshRig, ::testing::ValuesIn(kPaperModels), model_name);
