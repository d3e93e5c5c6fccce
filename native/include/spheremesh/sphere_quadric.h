#pragma once
// Spherical quadric error metric (SQEM, paper §2.1). For an oriented plane (p, n) and a sphere
// s = (q, r) in R^4, the signed distance of the sphere to the plane is d = n.(p - q) - r and
//   d^2 = 1/2 s^T A s - b^T s + c,   A = 2 nb nb^T,  b = 2 (n.p) nb,  c = (n.p)^2,  nb = (n, 1).
// Quadrics of planes, weighted by area, add up to the squared L2 distance of a region to s.
#include <Eigen/Core>

namespace spheremesh {

// Two whole cache lines (15 doubles, padded): the decimation reads a scattered node's at a time.
struct alignas(64) SphereQuadric {
  // Upper triangle of the symmetric A, row by row: a00 a01 a02 a03 a11 a12 a13 a22 a23 a33.
  double a[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  double b[4] = {0, 0, 0, 0};
  double c = 0;

  /// weight * (squared distance of a sphere to the plane through `point` with unit `normal`).
  static SphereQuadric from_plane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                                  double weight) {
    return from_plane(normal, normal.dot(point), weight);
  }
  /// The same for the plane {x : normal . x = offset}.
  static SphereQuadric from_plane(const Eigen::Vector3d& normal, double offset, double weight) {
    const double nb[4] = {normal.x(), normal.y(), normal.z(), 1.0};
    SphereQuadric q;
    int k = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i; j < 4; ++j) q.a[k++] = 2.0 * weight * nb[i] * nb[j];
    for (int i = 0; i < 4; ++i) q.b[i] = 2.0 * weight * offset * nb[i];
    q.c = weight * offset * offset;
    return q;
  }
  /// weight * |q - point|^2: a pull of the centre toward a point (radius left free).
  static SphereQuadric from_point(const Eigen::Vector3d& point, double weight);

  SphereQuadric& operator+=(const SphereQuadric& other) {
    for (int i = 0; i < 10; ++i) a[i] += other.a[i];
    for (int i = 0; i < 4; ++i) b[i] += other.b[i];
    c += other.c;
    return *this;
  }
  friend SphereQuadric operator+(SphereQuadric lhs, const SphereQuadric& rhs) { return lhs += rhs; }

  Eigen::Matrix4d matrix() const;   // A
  Eigen::Vector4d vector() const { return {b[0], b[1], b[2], b[3]}; }
  /// 1/2 s^T A s - b^T s + c; may be slightly negative through round-off (see clamped_cost).
  double evaluate(const Eigen::Vector4d& sphere) const;
  /// evaluate() clamped at 0: never negative, never NaN for finite input.
  double clamped_cost(const Eigen::Vector4d& sphere) const;
};

}  // namespace spheremesh
