#pragma once
// Meshed shapes whose distance to a sphere-mesh is known in closed form, for the tests.
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "spheremesh/triangle_mesh.h"

namespace spheremesh::test_shapes {

/// Icosahedron subdivided `levels` times, vertices pushed onto the sphere (centre 0, `radius`).
inline TriangleMesh icosphere(int levels, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoint;
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoint.find(key);
      if (found != midpoint.end()) return found->second;
      v.push_back((v[a] + v[b]).normalized());
      return midpoint[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> finer;
    for (const auto& tri : f) {
      const int ab = middle(tri[0], tri[1]), bc = middle(tri[1], tri[2]), ca = middle(tri[2], tri[0]);
      finer.insert(finer.end(), {{tri[0], ab, ca}, {tri[1], bc, ab}, {tri[2], ca, bc}, {ab, bc, ca}});
    }
    f = finer;
  }
  TriangleMesh mesh;
  mesh.vertices.resize(v.size(), 3);
  for (size_t i = 0; i < v.size(); ++i) mesh.vertices.row(i) = radius * v[i].transpose();
  mesh.triangles.resize(f.size(), 3);
  for (size_t i = 0; i < f.size(); ++i) mesh.triangles.row(i) = f[i].transpose();
  return mesh;
}

/// A capsule along z: the hull of spheres (0,0,0,radius) and (0,0,length,radius), meshed as a
/// surface of revolution with `segments` around and `segments / 4` rings per cap.
inline TriangleMesh capsule(double radius, double length, int segments) {
  std::vector<std::pair<double, double>> profile;  // (z, distance to the axis), pole to pole
  const int cap_rings = segments / 4;
  for (int k = 0; k <= cap_rings; ++k) {
    const double angle = -M_PI / 2 + (M_PI / 2) * k / cap_rings;
    profile.push_back({radius * std::sin(angle), radius * std::cos(angle)});
  }
  for (int k = 0; k <= cap_rings; ++k) {
    const double angle = (M_PI / 2) * k / cap_rings;
    profile.push_back({length + radius * std::sin(angle), radius * std::cos(angle)});
  }
  TriangleMesh mesh;
  const int rings = static_cast<int>(profile.size()) - 2;  // without the two poles
  mesh.vertices.resize(2 + rings * segments, 3);
  mesh.vertices.row(0) << 0, 0, profile.front().first;
  mesh.vertices.row(1) << 0, 0, profile.back().first;
  auto ring_vertex = [&](int ring, int s) { return 2 + ring * segments + (s % segments); };
  for (int ring = 0; ring < rings; ++ring)
    for (int s = 0; s < segments; ++s) {
      const double angle = 2 * M_PI * s / segments;
      const auto [z, rho] = profile[ring + 1];
      mesh.vertices.row(ring_vertex(ring, s)) << rho * std::cos(angle), rho * std::sin(angle), z;
    }
  std::vector<Eigen::Vector3i> f;
  for (int s = 0; s < segments; ++s) {
    f.push_back({0, ring_vertex(0, s + 1), ring_vertex(0, s)});
    f.push_back({1, ring_vertex(rings - 1, s), ring_vertex(rings - 1, s + 1)});
    for (int ring = 0; ring + 1 < rings; ++ring) {
      f.push_back({ring_vertex(ring, s), ring_vertex(ring, s + 1), ring_vertex(ring + 1, s + 1)});
      f.push_back({ring_vertex(ring, s), ring_vertex(ring + 1, s + 1), ring_vertex(ring + 1, s)});
    }
  }
  mesh.triangles.resize(f.size(), 3);
  for (size_t i = 0; i < f.size(); ++i) mesh.triangles.row(i) = f[i].transpose();
  return mesh;
}

/// Volume enclosed by a closed mesh (positive when its triangles face outward).
inline double signed_volume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (int t = 0; t < mesh.triangles.rows(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(t, 2)).transpose();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

}  // namespace spheremesh::test_shapes
