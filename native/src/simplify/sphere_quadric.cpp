#include "spheremesh/sphere_quadric.h"

#include <cmath>

namespace spheremesh {

SphereQuadric SphereQuadric::from_point(const Eigen::Vector3d& point, double weight) {
  // weight * |q - p|^2 = 1/2 q^T (2 weight I) q - (2 weight p)^T q + weight |p|^2.
  SphereQuadric q;
  q.a[0] = q.a[4] = q.a[7] = 2.0 * weight;
  for (int i = 0; i < 3; ++i) q.b[i] = 2.0 * weight * point[i];
  q.c = weight * point.squaredNorm();
  return q;
}

Eigen::Matrix4d SphereQuadric::matrix() const {
  Eigen::Matrix4d m;
  int k = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i; j < 4; ++j) m(i, j) = m(j, i) = a[k++];
  return m;
}

double SphereQuadric::evaluate(const Eigen::Vector4d& s) const {
  // 1/2 s^T A s from the upper triangle: diagonal terms halved, off-diagonal ones once.
  const double quadratic = 0.5 * (a[0] * s[0] * s[0] + a[4] * s[1] * s[1] + a[7] * s[2] * s[2] +
                                  a[9] * s[3] * s[3]) +
                           a[1] * s[0] * s[1] + a[2] * s[0] * s[2] + a[3] * s[0] * s[3] +
                           a[5] * s[1] * s[2] + a[6] * s[1] * s[3] + a[8] * s[2] * s[3];
  return quadratic - (b[0] * s[0] + b[1] * s[1] + b[2] * s[2] + b[3] * s[3]) + c;
}

double SphereQuadric::clamped_cost(const Eigen::Vector4d& sphere) const {
  const double cost = evaluate(sphere);
  return cost > 0.0 ? cost : 0.0;  // also maps NaN to 0 rather than poisoning a queue
}

}  // namespace spheremesh
