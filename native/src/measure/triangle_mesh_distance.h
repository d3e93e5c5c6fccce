#pragma once
// Unsigned distance from points to a triangle mesh (a triangle soup: no manifoldness needed),
// through the same bounding-volume hierarchy as the sphere-mesh distance.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "measure/aabb_tree.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// The point of triangle (a, b, c) nearest to `point` (Ericson, Real-Time Collision Detection,
/// §5.1.5). Degenerate triangles (zero area, repeated corners) give their nearest edge point.
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& point, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

struct TriangleMeshClosest {
  double distance;                // +inf for a mesh with no triangle
  Eigen::Vector3d closest_point;
  int triangle;                   // -1 for a mesh with no triangle
};

/// Builds the hierarchy over a mesh's triangles once, then answers many queries. Thread-safe
/// for concurrent queries.
class TriangleMeshDistance {
 public:
  /// Validates (InputError as validate_mesh) and copies the mesh; a mesh without triangles is
  /// accepted and every query returns +inf.
  explicit TriangleMeshDistance(const TriangleMesh& mesh);

  /// The nearest point of the mesh to `point`. `upper_bound`: only look for points closer
  /// than it (returns distance = upper_bound, triangle -1 if none is).
  TriangleMeshClosest closest(const Eigen::Vector3d& point,
                              double upper_bound = std::numeric_limits<double>::infinity()) const;

  const TriangleMesh& mesh() const { return mesh_; }

 private:
  TriangleMesh mesh_;
  AabbTree tree_;
};

}  // namespace spheremesh
