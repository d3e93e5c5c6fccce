#pragma once
// Small procedural shapes for the refit, skinning and deformation tests: closed tubes whose
// parts (segments along the axis, separate tubes) are known, so tests can say which spheres
// and vertices belong to which limb.
#include <cmath>

#include "spheremesh/collapse_hierarchy.h"
#include "spheremesh/decimation.h"
#include "spheremesh/mesh_preparation.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh::test {

/// A closed capsule-like tube along +x from `origin`: `rings` rings of `segments` vertices,
/// radius `radius`, over `length`, closed by a fan to one apex at each end (outward oriented).
inline TriangleMesh tube(double length, double radius, int rings, int segments,
                         const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
  TriangleMesh mesh;
  const int n = rings * segments + 2;
  mesh.vertices.resize(n, 3);
  for (int r = 0; r < rings; ++r) {
    const double x = length * r / (rings - 1);
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      mesh.vertices.row(r * segments + s) =
          (origin + Eigen::Vector3d(x, radius * std::cos(a), radius * std::sin(a))).transpose();
    }
  }
  const int start = n - 2, end = n - 1;
  mesh.vertices.row(start) = (origin - Eigen::Vector3d(radius, 0, 0)).transpose();
  mesh.vertices.row(end) = (origin + Eigen::Vector3d(length + radius, 0, 0)).transpose();
  mesh.triangles.resize(2 * (rings - 1) * segments + 2 * segments, 3);
  int t = 0;
  for (int r = 0; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const int a = r * segments + s, b = r * segments + (s + 1) % segments;
      const int c = a + segments, d = b + segments;
      mesh.triangles.row(t++) << a, b, d;
      mesh.triangles.row(t++) << a, d, c;
    }
  }
  for (int s = 0; s < segments; ++s) {
    const int s1 = (s + 1) % segments, last = (rings - 1) * segments;
    mesh.triangles.row(t++) << start, s1, s;
    mesh.triangles.row(t++) << end, last + s, last + s1;
  }
  return mesh;
}

/// Two meshes as one (the second's indices shifted): a mesh with two components.
inline TriangleMesh join(const TriangleMesh& first, const TriangleMesh& second) {
  TriangleMesh joined;
  joined.vertices.resize(first.vertices.rows() + second.vertices.rows(), 3);
  joined.vertices << first.vertices, second.vertices;
  joined.triangles.resize(first.triangles.rows() + second.triangles.rows(), 3);
  joined.triangles << first.triangles,
      (second.triangles.array() + static_cast<int>(first.vertices.rows())).matrix();
  return joined;
}

/// The whole hierarchy of a (clean) mesh with default options.
inline CollapseHierarchy whole_hierarchy(const TriangleMesh& mesh) {
  return build_hierarchy(prepare_mesh(mesh).mesh, DecimationOptions{});
}

}  // namespace spheremesh::test
