// The level's last fit on real meshes: the default (judged against the decimation's spheres)
// never ends with a larger H, M12 or M21, as `spheremesh evaluate` measures them, than the
// decimation's own spheres (`approximate --refine 0`). Small meshes of the cache, so that the
// measure's default sampling stays quick. Skips when the mesh cache is absent.
#include <gtest/gtest.h>

#include "mesh_fixtures.h"
#include "spheremesh/approximation.h"
#include "spheremesh/approximation_error.h"
#include "spheremesh/level_refinement.h"
#include "spheremesh/mesh_io.h"

using namespace spheremesh;

namespace {

struct Case {
  const char* file;
  int spheres;
};

class LastFitOnRealMesh : public ::testing::TestWithParam<Case> {};

}  // namespace

TEST_P(LastFitOnRealMesh, DefaultNeverWorseThanTheDecimationsSpheres) {
  const Case c = GetParam();
  const std::string path = fixtures::real_mesh(c.file);
  if (path.empty()) GTEST_SKIP() << c.file << " not in the mesh cache (run tools/fetch_meshes.py)";
  const Approximation result = approximate(read_mesh(path), c.spheres, DecimationOptions{});
  SphereMesh fitted = result.level.sphere_mesh;
  refine_level_spheres(result.prepared.mesh, result.level.vertex_sphere, fitted);
  const ApproximationError before = measure_error(result.prepared.mesh, result.level.sphere_mesh);
  const ApproximationError after = measure_error(result.prepared.mesh, fitted);
  EXPECT_LE(after.hausdorff, before.hausdorff);
  EXPECT_LE(after.mean_input_to_approximation, before.mean_input_to_approximation);
  EXPECT_LE(after.mean_approximation_to_input, before.mean_approximation_to_input);
}

// Beside three models of the table, sphere counts it does not use, where the level differs; the
// table's hand and a CAD part from beyond it, where the fit once ended worse than the decimation
// (a protrusion the peak rounds' coarser grid took for an enclosed void; an input face inside a
// void of the union, which only the measure's distance sees).
INSTANTIATE_TEST_SUITE_P(SmallMeshes, LastFitOnRealMesh,
                         ::testing::Values(Case{"eight.off", 50}, Case{"eight.off", 20}, Case{"elk.off", 30},
                                           Case{"cow.off", 50}, Case{"elephant.off", 25}, Case{"hand.off", 70},
                                           Case{"couplingdown.off", 50}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.find('.'));
                           return name + "_" + std::to_string(info.param.spheres);
                         });
