#include "spheremesh/sphere_fit.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace spheremesh {
namespace {

// A pivot smaller than this fraction of the matrix's largest diagonal entry counts as singular.
// Relative, so the test means the same for a model in millimetres or kilometres (SPEC §4.3).
constexpr double kRelativePivot = 1e-9;

template <int N>
bool solve_if_well_conditioned(const Eigen::Matrix<double, N, N>& m,
                               const Eigen::Matrix<double, N, 1>& rhs,
                               Eigen::Matrix<double, N, 1>& solution) {
  const double scale = m.diagonal().cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return false;
  const Eigen::LDLT<Eigen::Matrix<double, N, N>> ldlt(m);
  if (ldlt.info() != Eigen::Success) return false;
  const auto pivots = ldlt.vectorD();
  // Positive semi-definite input: a tiny or negative pivot means a (nearly) free direction.
  if (pivots.minCoeff() <= kRelativePivot * scale) return false;
  solution = ldlt.solve(rhs);
  return solution.allFinite();
}

// argmin over t in [lo, hi] of 1/2 a t^2 - beta t (a >= 0).
double minimise_1d(double a, double beta, double lo, double hi) {
  if (a > 0.0) return std::clamp(beta / a, lo, hi);
  return beta > 0.0 ? hi : lo;
}

SphereFit evaluated(const SphereQuadric& quadric, const Eigen::Vector4d& sphere) {
  return {sphere, quadric.clamped_cost(sphere)};
}

// Centre restricted to u + lambda (v - u), lambda in [0, 1], radius in [0, max_radius].
SphereFit fit_on_segment(const SphereQuadric& quadric, const Eigen::Matrix4d& a,
                         const Eigen::Vector4d& b, double max_radius, const Eigen::Vector3d& u,
                         const Eigen::Vector3d& v) {
  const Eigen::Vector3d mu = v - u;
  const Eigen::Vector4d s0(u.x(), u.y(), u.z(), 0.0);
  Eigen::Matrix<double, 4, 2> basis = Eigen::Matrix<double, 4, 2>::Zero();
  basis.block<3, 1>(0, 0) = mu;
  basis(3, 1) = 1.0;
  const Eigen::Matrix2d a2 = basis.transpose() * a * basis;
  const Eigen::Vector2d b2 = basis.transpose() * (b - a * s0);
  auto sphere_at = [&](double lambda, double radius) {
    const Eigen::Vector3d centre = u + lambda * mu;
    return Eigen::Vector4d(centre.x(), centre.y(), centre.z(), radius);
  };

  if (mu.squaredNorm() == 0.0 || !(a2(0, 0) > 0.0)) {
    // No segment to move along: midpoint, best radius.
    const double radius = minimise_1d(a2(1, 1), b2(1) - a2(1, 0) * 0.5, 0.0, max_radius);
    return evaluated(quadric, sphere_at(0.5, radius));
  }
  Eigen::Vector2d x;
  if (solve_if_well_conditioned<2>(a2, b2, x) && x(0) >= 0.0 && x(0) <= 1.0 && x(1) >= 0.0 &&
      x(1) <= max_radius) {
    return evaluated(quadric, sphere_at(x(0), x(1)));
  }
  // The optimum lies on a side of the box [0,1] x [0,R]: minimise along each, keep the best.
  SphereFit best{sphere_at(0.5, 0.0), std::numeric_limits<double>::infinity()};
  auto consider = [&](double lambda, double radius) {
    const SphereFit fit = evaluated(quadric, sphere_at(lambda, radius));
    if (fit.cost < best.cost) best = fit;
  };
  for (const double lambda : {0.0, 1.0}) {
    consider(lambda, minimise_1d(a2(1, 1), b2(1) - a2(1, 0) * lambda, 0.0, max_radius));
  }
  for (const double radius : {0.0, max_radius}) {
    consider(minimise_1d(a2(0, 0), b2(0) - a2(0, 1) * radius, 0.0, 1.0), radius);
  }
  return best;
}

}  // namespace

SphereFit fit_sphere(const SphereQuadric& quadric, double max_radius, const Eigen::Vector3d& u,
                     const Eigen::Vector3d& v) {
  max_radius = std::max(0.0, max_radius);
  const Eigen::Matrix4d a = quadric.matrix();
  const Eigen::Vector4d b = quadric.vector();

  Eigen::Vector4d free_optimum;
  if (solve_if_well_conditioned<4>(a, b, free_optimum)) {
    const double r = free_optimum(3);
    if (r >= 0.0 && r <= max_radius) return evaluated(quadric, free_optimum);
    // Convexity: the constrained optimum lies on the violated bound; minimise q with r fixed.
    const double bound = r < 0.0 ? 0.0 : max_radius;
    const Eigen::Matrix3d a_qq = a.topLeftCorner<3, 3>();
    const Eigen::Vector3d rhs = b.head<3>() - a.block<3, 1>(0, 3) * bound;
    Eigen::Vector3d centre;
    if (solve_if_well_conditioned<3>(a_qq, rhs, centre)) {
      return evaluated(quadric, Eigen::Vector4d(centre.x(), centre.y(), centre.z(), bound));
    }
  }
  return fit_on_segment(quadric, a, b, max_radius, u, v);
}

}  // namespace spheremesh
