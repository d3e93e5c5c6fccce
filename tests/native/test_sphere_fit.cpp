// The constrained minimiser on quadrics whose minimiser is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <random>

#include "spheremesh/sphere_fit.h"

using namespace spheremesh;

namespace {

// Planes tangent to the sphere (centre, radius) at `count` well-spread points.
SphereQuadric sampled_sphere_quadric(const Eigen::Vector3d& centre, double radius, int count) {
  SphereQuadric q;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count, ring = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d n(ring * std::cos(golden * i), ring * std::sin(golden * i), z);
    q += SphereQuadric::from_plane(centre + radius * n, n, 1.0);
  }
  return q;
}

}  // namespace

// The metric's defining property: the planes of a sphere's surface are fitted by that sphere.
TEST(SphereFit, DenselySampledSphereIsItsOwnMinimiser) {
  const Eigen::Vector3d centre(0.3, -1.2, 2.0);
  const SphereQuadric q = sampled_sphere_quadric(centre, 0.7, 500);
  const SphereFit fit = fit_sphere(q, 10.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  EXPECT_NEAR((fit.sphere.head<3>() - centre).norm(), 0.0, 1e-9);
  EXPECT_NEAR(fit.sphere[3], 0.7, 1e-9);
  EXPECT_NEAR(fit.cost, 0.0, 1e-12);
}

// Scale must not change which branch the minimiser takes (no absolute determinant threshold):
// the same sphere at a millimetre and a kilometre scale is found exactly.
TEST(SphereFit, ScaleDoesNotChangeTheAnswer) {
  for (const double scale : {1e-3, 1.0, 1e3}) {
    const SphereQuadric q = sampled_sphere_quadric(scale * Eigen::Vector3d(1, 2, 3), scale * 0.5, 200);
    const SphereFit fit = fit_sphere(q, scale * 10.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    EXPECT_NEAR(fit.sphere[3] / scale, 0.5, 1e-8) << "scale " << scale;
  }
}

// A cube's six face planes: the inscribed sphere touches them all.
TEST(SphereFit, CubeFacesGiveTheInscribedSphere) {
  SphereQuadric q;
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-1.0, 1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = side;
      q += SphereQuadric::from_plane(2.0 * n + Eigen::Vector3d(5, 5, 5), n, 1.0);
    }
  const SphereFit fit = fit_sphere(q, 100.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR((fit.sphere.head<3>() - Eigen::Vector3d(5, 5, 5)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(fit.sphere[3], 2.0, 1e-9);
}

// The radius bound is active: a sphere of radius 1 asked to stay below 0.4 gets exactly 0.4.
TEST(SphereFit, RadiusBoundIsRespected) {
  const SphereQuadric q = sampled_sphere_quadric(Eigen::Vector3d::Zero(), 1.0, 300);
  const SphereFit fit = fit_sphere(q, 0.4, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(fit.sphere[3], 0.4);
  // The finite sampling is not exactly symmetric, so the clamped fit drifts a little.
  EXPECT_NEAR(fit.sphere.head<3>().norm(), 0.0, 1e-3);
}

// One plane only (rank 1): the segment fallback keeps the centre between the merged spheres
// and a zero bound (a flat region has no width) gives radius 0.
TEST(SphereFit, SingularQuadricFallsBackToTheSegment) {
  const SphereQuadric q = SphereQuadric::from_plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0);
  const Eigen::Vector3d u(-1, 0, 0), v(1, 0, 0);
  const SphereFit fit = fit_sphere(q, 0.0, u, v);
  EXPECT_DOUBLE_EQ(fit.sphere[3], 0.0);
  EXPECT_NEAR(fit.sphere[2], 0.0, 1e-12);
  EXPECT_GE(fit.sphere[0], -1.0);
  EXPECT_LE(fit.sphere[0], 1.0);
  EXPECT_NEAR(fit.cost, 0.0, 1e-12);
}

// An empty quadric and coincident u, v: the fully degenerate branch still answers, finitely.
TEST(SphereFit, EmptyQuadricGivesTheMidpoint) {
  const SphereFit fit = fit_sphere(SphereQuadric{}, 1.0, Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, 1, 1));
  EXPECT_TRUE(fit.sphere.allFinite());
  EXPECT_NEAR((fit.sphere.head<3>() - Eigen::Vector3d(1, 1, 1)).norm(), 0.0, 1e-12);
  EXPECT_EQ(fit.cost, 0.0);
}

// Costs feed a priority queue: random quadrics must never give NaN or negative costs.
TEST(SphereFit, CostsAreNeverNegativeOrNaN) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    SphereQuadric q;
    const int planes = 1 + trial % 5;
    for (int p = 0; p < planes; ++p) {
      const Eigen::Vector3d n = Eigen::Vector3d(uniform(random), uniform(random), uniform(random)).normalized();
      q += SphereQuadric::from_plane(1e3 * Eigen::Vector3d(uniform(random), uniform(random), uniform(random)), n,
                                     std::abs(uniform(random)));
    }
    const Eigen::Vector3d u(uniform(random), uniform(random), uniform(random));
    const SphereFit fit = fit_sphere(q, std::abs(uniform(random)), u, u + Eigen::Vector3d(uniform(random), 0, 0));
    ASSERT_TRUE(std::isfinite(fit.cost));
    ASSERT_GE(fit.cost, 0.0);
    ASSERT_TRUE(fit.sphere.allFinite());
  }
}

// The decimation's shortcut: an answer given for a floor of the bound is fit_sphere's for every
// bound above it, bit for bit; a fit the bound would cut (a sphere of radius 1 under a floor of
// 0.4) or a singular quadric (a flat region) gets no answer.
TEST(SphereFit, SlackBoundAnswerHoldsForEveryLargerBound) {
  const SphereQuadric round = sampled_sphere_quadric(Eigen::Vector3d(0.2, 0.1, -0.3), 1.0, 300);
  const Eigen::Vector3d u(0, 0, 0), v(0.5, 0, 0);
  ASSERT_TRUE(fit_sphere_if_bound_slack(round, 1.5, u, v).has_value());
  EXPECT_NEAR(fit_sphere_if_bound_slack(round, 1.5, u, v)->sphere[3], 1.0, 1e-9);
  EXPECT_FALSE(fit_sphere_if_bound_slack(round, 0.4, u, v).has_value());
  const SphereQuadric flat = SphereQuadric::from_plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0);
  EXPECT_FALSE(fit_sphere_if_bound_slack(flat, 1.0, u, v).has_value());

  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  int answered = 0, inward = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // Planes around a point, facing out or (every third trial) in, so the free radius is
    // positive or negative; floors from far below to far above it.
    SphereQuadric q;
    const Eigen::Vector3d centre(uniform(random), uniform(random), uniform(random));
    const double radius = 0.5 + 0.5 * std::abs(uniform(random));
    for (int p = 0; p < 8; ++p) {
      const Eigen::Vector3d n = Eigen::Vector3d(uniform(random), uniform(random), uniform(random)).normalized();
      q += SphereQuadric::from_plane(centre + radius * n, trial % 3 == 0 ? Eigen::Vector3d(-n) : n,
                                     std::abs(uniform(random)) + 0.1);
    }
    const Eigen::Vector3d a = centre + 0.3 * Eigen::Vector3d(uniform(random), uniform(random), uniform(random));
    const Eigen::Vector3d b = centre + 0.3 * Eigen::Vector3d(uniform(random), uniform(random), uniform(random));
    const double floor = 2.0 * radius * std::abs(uniform(random));
    const std::optional<SphereFit> shortcut = fit_sphere_if_bound_slack(q, floor, a, b);
    if (!shortcut) continue;
    ++answered;
    if (shortcut->sphere[3] == 0.0) ++inward;
    for (const double bound : {floor, 1.5 * floor + 1e-3, 10.0 * floor + 1.0}) {
      const SphereFit exact = fit_sphere(q, bound, a, b);
      ASSERT_EQ(std::memcmp(exact.sphere.data(), shortcut->sphere.data(), sizeof(double) * 4), 0)
          << "trial " << trial << " bound " << bound;
      ASSERT_EQ(std::memcmp(&exact.cost, &shortcut->cost, sizeof(double)), 0) << "trial " << trial;
    }
  }
  // Both kinds of answer occur: free radii within the floor and radii clamped to 0.
  EXPECT_GT(answered - inward, 200);
  EXPECT_GT(inward, 200);
}
