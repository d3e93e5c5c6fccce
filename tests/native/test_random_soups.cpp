// Random triangle soups (coincident points, repeated and flipped faces, slivers, several
// parts): the engine must either approximate them or throw InputError — never crash, hang or
// return NaN. This is the native side of "never crash Blender"; run it under the sanitizer
// build (-DSPHEREMESH_SANITIZE=ON) too.
#include <gtest/gtest.h>

#include <random>

#include "spheremesh/approximation.h"
#include "spheremesh/errors.h"

using namespace spheremesh;

TEST(RandomSoups, ApproximateOrRejectNeverCrash) {
  std::mt19937 random(2013);
  int approximated = 0, rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 3 + static_cast<int>(random() % 40), m = 1 + static_cast<int>(random() % 80);
    TriangleMesh soup;
    soup.vertices.resize(n, 3);
    // Coordinates on a coarse lattice so that coincident points and flat pieces are common.
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) soup.vertices(i, k) = static_cast<double>(random() % 4) * 0.5;
    soup.triangles.resize(m, 3);
    for (int t = 0; t < m; ++t)
      for (int k = 0; k < 3; ++k) soup.triangles(t, k) = static_cast<int>(random() % n);
    DecimationOptions options;
    options.enrichment = (trial % 3 == 0) ? 0.3 : 0.0;
    options.sigma = (trial % 2) ? 1.0 : 0.0;
    try {
      const int spheres = 1 + static_cast<int>(random() % 5);
      const Approximation result = approximate(soup, spheres, options);
      ASSERT_TRUE(result.level.sphere_mesh.spheres.allFinite());
      ASSERT_EQ(result.level.sphere_mesh.spheres.rows(), spheres);
      EXPECT_NO_THROW(validate_sphere_mesh(result.level.sphere_mesh));
      ++approximated;
    } catch (const InputError&) {
      ++rejected;  // too few usable vertices for the count, or nothing usable at all
    }
  }
  // Both outcomes must actually occur, or the soups are not testing what they claim.
  EXPECT_GT(approximated, 100);
  EXPECT_GT(rejected, 0);
}
