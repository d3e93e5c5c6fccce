#pragma once
// Small meshes built in code, with known geometry, for the unit tests; and the real meshes of
// docs/data.md, found through SPHEREMESH_MESH_DIR (tools/fetch_meshes.py fills that cache).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "spheremesh/triangle_mesh.h"

namespace fixtures {

using spheremesh::TriangleMesh;

inline TriangleMesh from_lists(const std::vector<Eigen::Vector3d>& v, const std::vector<Eigen::Vector3i>& f) {
  TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i) mesh.vertices.row(i) = v[i].transpose();
  mesh.triangles.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t t = 0; t < f.size(); ++t) mesh.triangles.row(t) = f[t].transpose();
  return mesh;
}

/// Subdivided icosahedron on the sphere (centre, radius), outward oriented.
inline TriangleMesh icosphere(int subdivisions, double radius = 1.0,
                              const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                    {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (auto& p : v) p.normalize();
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> middle;
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return middle[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> finer;
    for (const auto& tri : f) {
      const int ab = midpoint(tri[0], tri[1]), bc = midpoint(tri[1], tri[2]), ca = midpoint(tri[2], tri[0]);
      finer.insert(finer.end(), {{tri[0], ab, ca}, {tri[1], bc, ab}, {tri[2], ca, bc}, {ab, bc, ca}});
    }
    f = std::move(finer);
  }
  for (auto& p : v) p = centre + radius * p;
  return from_lists(v, f);
}

/// Closed capsule along x: a cylinder of `length` between the centres of two hemispherical
/// caps of `radius`. `segments` around, `rings` along the cylinder, `cap_rings` per cap.
inline TriangleMesh capsule(double length, double radius, int segments, int rings, int cap_rings) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  // Profile from the -x pole to the +x pole: (x, ring radius).
  std::vector<std::pair<double, double>> profile;
  for (int i = 1; i <= cap_rings; ++i) {
    const double a = M_PI / 2 * (1.0 - double(i) / cap_rings);
    profile.push_back({-length / 2 - radius * std::sin(a), radius * std::cos(a)});
  }
  for (int i = 1; i < rings; ++i) profile.push_back({-length / 2 + length * i / rings, radius});
  for (int i = 0; i < cap_rings; ++i) {
    const double a = M_PI / 2 * double(i) / cap_rings;
    profile.push_back({length / 2 + radius * std::sin(a), radius * std::cos(a)});
  }
  v.push_back({-length / 2 - radius, 0, 0});
  for (const auto& [x, r] : profile)
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * M_PI * s / segments;
      v.push_back({x, r * std::cos(phi), r * std::sin(phi)});
    }
  v.push_back({length / 2 + radius, 0, 0});
  const int last = static_cast<int>(v.size()) - 1;
  const int ring_count = static_cast<int>(profile.size());
  auto at = [&](int ring, int s) { return 1 + ring * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) f.push_back({0, at(0, s + 1), at(0, s)});
  for (int ring = 0; ring + 1 < ring_count; ++ring)
    for (int s = 0; s < segments; ++s) {
      f.push_back({at(ring, s), at(ring, s + 1), at(ring + 1, s + 1)});
      f.push_back({at(ring, s), at(ring + 1, s + 1), at(ring + 1, s)});
    }
  for (int s = 0; s < segments; ++s) f.push_back({last, at(ring_count - 1, s), at(ring_count - 1, s + 1)});
  return from_lists(v, f);
}

/// Closed box [-sx/2, sx/2] x [-sy/2, sy/2] x [-sz/2, sz/2], each face an n x n grid.
inline TriangleMesh box(double sx, double sy, double sz, int n) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  const Eigen::Vector3d half(sx / 2, sy / 2, sz / 2);
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-1.0, 1.0}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const int base = static_cast<int>(v.size());
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          Eigen::Vector3d p;
          p[axis] = side * half[axis];
          p[a] = half[a] * (2.0 * i / n - 1.0);
          p[b] = half[b] * (2.0 * j / n - 1.0);
          v.push_back(p);
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int p00 = base + i * (n + 1) + j, p10 = p00 + n + 1, p01 = p00 + 1, p11 = p10 + 1;
          // (a, b, axis) is right-handed: counter-clockwise in (a, b) faces +axis.
          if (side > 0) {
            f.push_back({p00, p10, p11});
            f.push_back({p00, p11, p01});
          } else {
            f.push_back({p00, p11, p10});
            f.push_back({p00, p01, p11});
          }
        }
    }
  // Faces share their border vertices only by position: prepare_mesh welds them.
  return from_lists(v, f);
}

/// Flat open n x n grid of unit cells in the z = 0 plane.
inline TriangleMesh flat_grid(int n) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> f;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) v.push_back({double(i), double(j), 0.0});
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int p = i * (n + 1) + j;
      f.push_back({p, p + n + 1, p + n + 2});
      f.push_back({p, p + n + 2, p + 1});
    }
  return from_lists(v, f);
}

/// Path of a real mesh in the cache, or "" when it is not there (the test then skips).
inline std::string real_mesh(const std::string& name) {
  const char* dir = std::getenv("SPHEREMESH_MESH_DIR");
  const std::string base = dir && *dir ? dir : std::string(std::getenv("HOME") ? std::getenv("HOME") : "") + "/.cache/spheremesh/meshes";
  const std::string path = base + "/" + name;
  return std::filesystem::exists(path) ? path : std::string();
}

}  // namespace fixtures
