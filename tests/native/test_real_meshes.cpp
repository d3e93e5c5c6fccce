// The real meshes of docs/data.md at the paper's sphere counts: exact counts and a valid complex
// whatever the mesh's flaws. Skips when the mesh cache is absent (tools/fetch_meshes.py).
#include <gtest/gtest.h>

#include <set>

#include "mesh_fixtures.h"
#include "spheremesh/approximation.h"
#include "spheremesh/directional_width.h"
#include "spheremesh/mesh_io.h"

using namespace spheremesh;

namespace {

struct Case {
  const char* file;
  int spheres;
};

class RealMesh : public ::testing::TestWithParam<Case> {};

}  // namespace

// Counts exact, radii finite and within the width bound, indices valid, wire edges in no
// triangle, and the level read from the whole record equal to a decimation stopped there.
TEST_P(RealMesh, ValidSphereMeshAtThePapersCount) {
  const Case c = GetParam();
  const std::string path = fixtures::real_mesh(c.file);
  if (path.empty()) GTEST_SKIP() << c.file << " not in the mesh cache (run tools/fetch_meshes.py)";
  const Approximation result = approximate(read_mesh(path), c.spheres, DecimationOptions{});
  const SphereMesh& sm = result.level.sphere_mesh;
  ASSERT_EQ(sm.spheres.rows(), c.spheres);
  EXPECT_NO_THROW(validate_sphere_mesh(sm));
  const double diagonal = bounding_box_diagonal(result.prepared.mesh.vertices);
  for (Eigen::Index s = 0; s < sm.spheres.rows(); ++s) {
    ASSERT_TRUE(sm.spheres.row(s).allFinite());
    ASSERT_GE(sm.spheres(s, 3), 0.0);
    ASSERT_LE(sm.spheres(s, 3), kRadiusBoundFactor * diagonal);
  }
  std::set<std::pair<int, int>> sides;
  for (Eigen::Index t = 0; t < sm.triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = sm.triangles(t, k), b = sm.triangles(t, (k + 1) % 3);
      sides.insert({std::min(a, b), std::max(a, b)});
    }
  for (Eigen::Index e = 0; e < sm.edges.rows(); ++e) {
    EXPECT_FALSE(sides.count({sm.edges(e, 0), sm.edges(e, 1)})) << "wire edge " << e << " in a triangle";
  }
  for (const int s : result.level.vertex_sphere) ASSERT_TRUE(s >= 0 && s < c.spheres);

  DecimationOptions straight;
  straight.target_spheres = c.spheres;
  const SphereMeshLevel direct = extract_level(build_hierarchy(result.prepared.mesh, straight), c.spheres);
  EXPECT_EQ(direct.sphere_mesh.spheres, sm.spheres);
  EXPECT_EQ(direct.sphere_mesh.edges, sm.edges);
  EXPECT_EQ(direct.sphere_mesh.triangles, sm.triangles);
}

INSTANTIATE_TEST_SUITE_P(Paper, RealMesh,
                         ::testing::Values(Case{"elephant.off", 45}, Case{"camel.off", 50},
                                           Case{"elk.off", 45}, Case{"hand.off", 70},
                                           Case{"bunny00.off", 50}, Case{"fandisk.off", 50},
                                           Case{"cow.off", 50}, Case{"eight.off", 50},
                                           Case{"elephant-with-holes.off", 50}),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.find('.'));
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });
