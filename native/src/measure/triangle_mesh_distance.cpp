// Point-triangle closest points and the BVH over a triangle mesh.
#include "measure/triangle_mesh_distance.h"

namespace spheremesh {

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Voronoi regions of the corners, then of the edges, else the face (Ericson §5.1.5).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double denominator = d1 - d3;
    return denominator > 0.0 ? Eigen::Vector3d(a + (d1 / denominator) * ab) : a;
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double denominator = d2 - d6;
    return denominator > 0.0 ? Eigen::Vector3d(a + (d2 / denominator) * ac) : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double denominator = (d4 - d3) + (d5 - d6);
    return denominator > 0.0 ? Eigen::Vector3d(b + ((d4 - d3) / denominator) * (c - b)) : b;
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return a;  // zero-area triangle that no edge region claimed
  return a + ab * (vb / sum) + ac * (vc / sum);
}

TriangleMeshDistance::TriangleMeshDistance(const TriangleMesh& mesh) : mesh_(mesh) {
  validate_mesh(mesh_);
  const int count = static_cast<int>(mesh_.triangles.rows());
  BoxCorners box_min(count, 3), box_max(count, 3);
  for (int t = 0; t < count; ++t) {
    const auto a = mesh_.vertices.row(mesh_.triangles(t, 0));
    const auto b = mesh_.vertices.row(mesh_.triangles(t, 1));
    const auto c = mesh_.vertices.row(mesh_.triangles(t, 2));
    box_min.row(t) = a.cwiseMin(b).cwiseMin(c);
    box_max.row(t) = a.cwiseMax(b).cwiseMax(c);
  }
  tree_ = build_aabb_tree(box_min, box_max);
}

TriangleMeshClosest TriangleMeshDistance::closest(const Eigen::Vector3d& point, double upper_bound) const {
  auto corner = [&](int t, int k) -> Eigen::Vector3d {
    return mesh_.vertices.row(mesh_.triangles(t, k)).transpose();
  };
  double best = 0.0;
  const int nearest = closest_primitive(
      tree_, point,
      [&](int t) {
        return (closest_point_on_triangle(point, corner(t, 0), corner(t, 1), corner(t, 2)) - point).norm();
      },
      best, upper_bound);
  if (nearest < 0) return {best, point, -1};
  return {best, closest_point_on_triangle(point, corner(nearest, 0), corner(nearest, 1), corner(nearest, 2)),
          nearest};
}

}  // namespace spheremesh
