#pragma once
// Meshed shapes whose distance to a sphere-mesh is known in closed form, for the tests.
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "mesh_fixtures.h"
#include "spheremesh/sphere_mesh.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh::test_shapes {

/// Icosahedron subdivided `levels` times, vertices pushed onto the sphere (centre 0, `radius`).
inline TriangleMesh icosphere(int levels, double radius) { return fixtures::icosphere(levels, radius); }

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

/// The slabs of an icosahedron of circumradius `centre_radius`, every sphere of radius
/// `sphere_radius`: a hollow shell when the spheres are too small to fill it (the shape the
/// decimation leaves on thick parts), whose union's boundary has an enclosed void inside.
inline SphereMesh hollow_shell(double centre_radius, double sphere_radius) {
  const TriangleMesh icosahedron = fixtures::icosphere(0, centre_radius);
  SphereMesh shell;
  shell.spheres.resize(icosahedron.vertices.rows(), 4);
  shell.spheres.leftCols<3>() = icosahedron.vertices;
  shell.spheres.col(3).setConstant(sphere_radius);
  shell.edges.resize(0, 2);
  shell.triangles = icosahedron.triangles;
  return shell;
}

}  // namespace spheremesh::test_shapes
