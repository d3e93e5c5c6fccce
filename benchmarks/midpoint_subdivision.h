#pragma once
// Finer versions of the cached meshes for the benchmarks.
#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "spheremesh/triangle_mesh.h"

// One step of midpoint subdivision: every triangle into four, a new vertex at each edge's
// midpoint (shared by the edge's two triangles). #V + #E vertices, 4 #F triangles.
inline spheremesh::TriangleMesh midpoint_subdivision(const spheremesh::TriangleMesh& mesh) {
  const Eigen::Index n = mesh.vertices.rows();
  std::unordered_map<std::int64_t, int> edge_midpoint;
  edge_midpoint.reserve(2 * mesh.triangles.rows());
  std::vector<Eigen::Vector3d> midpoints;
  const auto midpoint = [&](int a, int b) {
    const std::int64_t key = std::int64_t(std::min(a, b)) * n + std::max(a, b);
    const auto [it, inserted] = edge_midpoint.try_emplace(key, static_cast<int>(n + midpoints.size()));
    if (inserted) midpoints.push_back(0.5 * (mesh.vertices.row(a) + mesh.vertices.row(b)).transpose());
    return it->second;
  };
  spheremesh::TriangleMesh finer;
  finer.triangles.resize(4 * mesh.triangles.rows(), 3);
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    const int a = mesh.triangles(t, 0), b = mesh.triangles(t, 1), c = mesh.triangles(t, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    finer.triangles.row(4 * t + 0) << a, ab, ca;
    finer.triangles.row(4 * t + 1) << b, bc, ab;
    finer.triangles.row(4 * t + 2) << c, ca, bc;
    finer.triangles.row(4 * t + 3) << ab, bc, ca;
  }
  finer.vertices.resize(n + static_cast<Eigen::Index>(midpoints.size()), 3);
  finer.vertices.topRows(n) = mesh.vertices;
  for (size_t i = 0; i < midpoints.size(); ++i) finer.vertices.row(n + i) = midpoints[i].transpose();
  return finer;
}
