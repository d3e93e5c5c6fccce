// The constrained minimiser on quadrics whose minimiser is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "simplify/sphere_fit.h"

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

// The decimation's shortcut: with a floor of the bound, the answer is fit_sphere's for the true
// bound, bit for bit, and the true bound is asked for only when the floor could cut the fit (a
// sphere of radius 1 under a floor of 0.4) or cannot vouch for it (a flat region's singular
// quadric, whose fallback reads the bound).
TEST(SphereFit, BoundFloorGivesTheTrueBoundsFit) {
  int asked = 0;
  const auto fit_with = [&](const SphereQuadric& q, double floor, double bound, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b) {
    return fit_sphere_with_bound_floor(q, floor, [&] { ++asked; return bound; }, a, b);
  };
  const auto same = [](const SphereFit& x, const SphereFit& y) {
    return std::memcmp(x.sphere.data(), y.sphere.data(), sizeof(double) * 4) == 0 &&
           std::memcmp(&x.cost, &y.cost, sizeof(double)) == 0;
  };
  const SphereQuadric round = sampled_sphere_quadric(Eigen::Vector3d(0.2, 0.1, -0.3), 1.0, 300);
  const Eigen::Vector3d u(0, 0, 0), v(0.5, 0, 0);
  EXPECT_TRUE(same(fit_with(round, 1.5, 2.0, u, v), fit_sphere(round, 2.0, u, v)));
  EXPECT_EQ(asked, 0);
  EXPECT_NEAR(fit_with(round, 1.5, 2.0, u, v).sphere[3], 1.0, 1e-9);
  asked = 0;
  const SphereFit cut = fit_with(round, 0.4, 0.6, u, v);
  EXPECT_EQ(asked, 1);
  EXPECT_TRUE(same(cut, fit_sphere(round, 0.6, u, v)));
  EXPECT_DOUBLE_EQ(cut.sphere[3], 0.6);
  asked = 0;
  const SphereQuadric flat = SphereQuadric::from_plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0);
  EXPECT_TRUE(same(fit_with(flat, 0.0, 0.3, u, v), fit_sphere(flat, 0.3, u, v)));
  EXPECT_EQ(asked, 1);

  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  int without_bound = 0, clamped_to_zero = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // Planes around a point, facing out or (every third trial) in, so the free radius is
    // positive or negative; floors from far below to far above it, true bounds above those.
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
    for (const double bound : {floor, 1.5 * floor + 1e-3, 10.0 * floor + 1.0}) {
      asked = 0;
      const SphereFit fit = fit_with(q, floor, bound, a, b);
      ASSERT_TRUE(same(fit, fit_sphere(q, bound, a, b))) << "trial " << trial << " bound " << bound;
      ASSERT_LE(asked, 1);
      if (asked == 0 && bound == floor) {
        ++without_bound;
        if (fit.sphere[3] == 0.0) ++clamped_to_zero;
      }
    }
  }
  // Both kinds of answer that need no bound occur: free radii within the floor and radii
  // clamped to 0.
  EXPECT_GT(without_bound - clamped_to_zero, 200);
  EXPECT_GT(clamped_to_zero, 200);
}
