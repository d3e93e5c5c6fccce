#include "spheremesh/mesh_adjacency.h"

#include <algorithm>

namespace spheremesh {

bool MeshAdjacency::on_boundary(int i) const {
  for (int k = neighbour_offsets[i]; k < neighbour_offsets[i + 1]; ++k)
    if (edge_triangle_count[k] == 1) return true;
  return false;
}

MeshAdjacency mesh_adjacency(const TriangleMesh& mesh) {
  const int n = static_cast<int>(mesh.vertices.rows());
  const int m = static_cast<int>(mesh.triangles.rows());
  MeshAdjacency adjacency;

  // Vertex -> triangles by counting sort.
  adjacency.triangle_offsets.assign(n + 1, 0);
  for (int t = 0; t < m; ++t)
    for (int k = 0; k < 3; ++k) ++adjacency.triangle_offsets[mesh.triangles(t, k) + 1];
  for (int i = 0; i < n; ++i) adjacency.triangle_offsets[i + 1] += adjacency.triangle_offsets[i];
  adjacency.vertex_triangles.resize(adjacency.triangle_offsets[n]);
  adjacency.vertex_corners.resize(adjacency.triangle_offsets[n]);
  std::vector<int> fill(adjacency.triangle_offsets.begin(), adjacency.triangle_offsets.end() - 1);
  for (int t = 0; t < m; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int slot = fill[mesh.triangles(t, k)]++;
      adjacency.vertex_triangles[slot] = t;
      adjacency.vertex_corners[slot] = 3 * t + k;
    }
  }

  // Each triangle side seen from both ends: every vertex collects its sides' other ends, with
  // repeats (one per triangle on that edge), then sorts its own short list.
  std::vector<int> ends(2 * static_cast<size_t>(adjacency.triangle_offsets[n]));
  std::vector<int> end_offsets(n + 1, 0);
  for (int i = 0; i < n; ++i) end_offsets[i + 1] = 2 * adjacency.triangle_offsets[i + 1];
  std::copy(end_offsets.begin(), end_offsets.end() - 1, fill.begin());
  for (int t = 0; t < m; ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles(t, k), b = mesh.triangles(t, (k + 1) % 3);
      ends[fill[a]++] = b;
      ends[fill[b]++] = a;
    }
  }
  adjacency.neighbour_offsets.assign(n + 1, 0);
  adjacency.neighbours.reserve(ends.size() / 2);
  adjacency.edge_triangle_count.reserve(ends.size() / 2);
  for (int i = 0; i < n; ++i) {
    const auto begin = ends.begin() + end_offsets[i], end = ends.begin() + fill[i];
    std::sort(begin, end);
    for (auto it = begin; it != end;) {
      auto run = it;
      while (run != end && *run == *it) ++run;
      if (*it != i) {
        adjacency.neighbours.push_back(*it);
        adjacency.edge_triangle_count.push_back(static_cast<int>(run - it));
      }
      it = run;
    }
    adjacency.neighbour_offsets[i + 1] = static_cast<int>(adjacency.neighbours.size());
  }
  return adjacency;
}

}  // namespace spheremesh
