#include "simplify/sphere_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "simd/sphere_fit_conditioning.h"

namespace spheremesh {
namespace {

// LDL^T of a small symmetric positive semi-definite m without pivoting (no square roots, one
// division per pivot: this runs for every pair the decimation scores); false when a pivot is
// relatively tiny (the system is singular for our purpose). The pivots are those of a
// Cholesky factorisation squared, so the test is the same. Without pivoting, the factor's
// leading K x K part is the factor of m's leading K x K block.
template <int N>
struct Ldlt {
  double l[N][N];  // unit lower triangle
  double inverse_d[N];
};

template <int N>
bool factor(const double (&m)[N][N], Ldlt<N>& f) {
  double d[N];
#pragma GCC unroll 4
  for (int j = 0; j < N; ++j) {
    double pivot = m[j][j];
#pragma GCC unroll 4
    for (int k = 0; k < j; ++k) pivot -= f.l[j][k] * f.l[j][k] * d[k];
    if (!(pivot > kFitRelativePivot * m[j][j])) return false;
    d[j] = pivot;
    f.inverse_d[j] = 1.0 / pivot;
#pragma GCC unroll 4
    for (int i = j + 1; i < N; ++i) {
      double s = m[i][j];
#pragma GCC unroll 4
      for (int k = 0; k < j; ++k) s -= f.l[i][k] * f.l[j][k] * d[k];
      f.l[i][j] = s * f.inverse_d[j];
    }
  }
  return true;
}

// Solves with the leading K x K block of the factored matrix.
template <int K, int N>
void solve(const Ldlt<N>& f, const double (&rhs)[K], double (&x)[K]) {
  static_assert(K <= N);
  double y[K];
#pragma GCC unroll 4
  for (int i = 0; i < K; ++i) {
    double s = rhs[i];
#pragma GCC unroll 4
    for (int k = 0; k < i; ++k) s -= f.l[i][k] * y[k];
    y[i] = s;
  }
#pragma GCC unroll 4
  for (int i = K - 1; i >= 0; --i) {
    double s = y[i] * f.inverse_d[i];
#pragma GCC unroll 4
    for (int k = i + 1; k < K; ++k) s -= f.l[k][i] * x[k];
    x[i] = s;
  }
}

template <int N>
bool solve_spd(const double (&m)[N][N], const double (&rhs)[N], double (&x)[N]) {
  Ldlt<N> f;
  if (!factor(m, f)) return false;
  solve<N>(f, rhs, x);
  return true;
}

void unpack(const SphereQuadric& q, double (&a)[4][4]) {
  int k = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i; j < 4; ++j) a[i][j] = a[j][i] = q.a[k++];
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
SphereFit fit_on_segment(const SphereQuadric& quadric, double max_radius, const Eigen::Vector3d& u,
                         const Eigen::Vector3d& v) {
  const Eigen::Matrix4d a = quadric.matrix();
  const Eigen::Vector3d mu = v - u;
  const Eigen::Vector4d s0(u.x(), u.y(), u.z(), 0.0);
  Eigen::Matrix<double, 4, 2> basis = Eigen::Matrix<double, 4, 2>::Zero();
  basis.block<3, 1>(0, 0) = mu;
  basis(3, 1) = 1.0;
  const Eigen::Matrix2d a2 = basis.transpose() * a * basis;
  const Eigen::Vector2d b2 = basis.transpose() * (quadric.vector() - a * s0);
  auto sphere_at = [&](double lambda, double radius) {
    const Eigen::Vector3d centre = u + lambda * mu;
    return Eigen::Vector4d(centre.x(), centre.y(), centre.z(), radius);
  };

  if (mu.squaredNorm() == 0.0 || !(a2(0, 0) > 0.0)) {
    // No segment to move along: midpoint, best radius.
    const double radius = minimise_1d(a2(1, 1), b2(1) - a2(1, 0) * 0.5, 0.0, max_radius);
    return evaluated(quadric, sphere_at(0.5, radius));
  }
  const double m2[2][2] = {{a2(0, 0), a2(0, 1)}, {a2(1, 0), a2(1, 1)}};
  const double r2[2] = {b2(0), b2(1)};
  double x[2];
  if (solve_spd<2>(m2, r2, x) && x[0] >= 0.0 && x[0] <= 1.0 && x[1] >= 0.0 && x[1] <= max_radius) {
    return evaluated(quadric, sphere_at(x[0], x[1]));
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

SphereFit fit_sphere_with_bound_floor(const SphereQuadric& quadric, double max_radius_floor,
                                      double (*max_radius_of)(const void*), const void* context,
                                      const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  // max_radius is the floor until the answer could depend on more, then the true bound.
  double max_radius = std::max(0.0, max_radius_floor);
  bool bound_is_exact = max_radius_of == nullptr;
  const auto make_exact = [&] {
    if (bound_is_exact) return;
    max_radius = std::max(0.0, max_radius_of(context));
    bound_is_exact = true;
  };
  double a[4][4];
  unpack(quadric, a);
  Ldlt<4> f;
  if (!factor(a, f)) {
    make_exact();
    return fit_on_segment(quadric, max_radius, u, v);
  }
  const Eigen::Vector3d middle = 0.5 * (u + v);
  const double span = (v - u).norm();
  // A larger bound only widens the reach, so what is plausible under the floor stays so.
  const auto plausible = [&](const double* centre) {
    const double reach = kFitMaxRelativeReach * (span + max_radius) + 1e-300;
    return (Eigen::Vector3d(centre[0], centre[1], centre[2]) - middle).squaredNorm() <= reach * reach;
  };
  const auto plausible_for_the_true_bound = [&](const double* centre) {
    if (plausible(centre)) return true;
    make_exact();
    return plausible(centre);
  };

  double s[4];
  solve<4>(f, quadric.b, s);
  if (!plausible_for_the_true_bound(s)) return fit_on_segment(quadric, max_radius, u, v);
  if (s[3] > max_radius) make_exact();  // the floor would cut it: the true bound decides
  if (s[3] >= 0.0 && s[3] <= max_radius) {
    // At the free optimum A s = b, so the cost is c - 1/2 b.s.
    const double cost = quadric.c - 0.5 * (quadric.b[0] * s[0] + quadric.b[1] * s[1] +
                                           quadric.b[2] * s[2] + quadric.b[3] * s[3]);
    return {Eigen::Vector4d(s[0], s[1], s[2], s[3]), cost > 0.0 ? cost : 0.0};
  }
  // Convexity: the constrained optimum lies on the violated bound; minimise q with r fixed.
  // The centre block is the leading 3 x 3 one: its factor is already there.
  const double bound = s[3] < 0.0 ? 0.0 : max_radius;
  const double rhs[3] = {quadric.b[0] - a[0][3] * bound, quadric.b[1] - a[1][3] * bound,
                         quadric.b[2] - a[2][3] * bound};
  double q[3];
  solve<3>(f, rhs, q);
  if (!plausible_for_the_true_bound(q)) return fit_on_segment(quadric, max_radius, u, v);
  return evaluated(quadric, Eigen::Vector4d(q[0], q[1], q[2], bound));
}

SphereFit fit_sphere(const SphereQuadric& quadric, double max_radius, const Eigen::Vector3d& u,
                     const Eigen::Vector3d& v) {
  return fit_sphere_with_bound_floor(quadric, max_radius, nullptr, nullptr, u, v);
}

}  // namespace spheremesh
