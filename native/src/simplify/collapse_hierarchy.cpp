#include "spheremesh/collapse_hierarchy.h"

#include <algorithm>
#include <string>
#include <tuple>
#include <vector>

#include "spheremesh/errors.h"

namespace spheremesh {

void induce_complex(const Triangles& mesh_triangles, const std::vector<int>& vertex_sphere,
                    Edges& wire_edges, Triangles& triangles) {
  std::vector<std::array<int, 3>> sorted_triangles;  // sorted corners, for deduplication
  std::vector<std::array<int, 3>> oriented;          // the first orientation met
  std::vector<std::pair<int, int>> edges;            // 2-sphere images and triangle sides
  std::vector<std::pair<int, int>> triangle_sides;
  for (Eigen::Index t = 0; t < mesh_triangles.rows(); ++t) {
    const int a = vertex_sphere[mesh_triangles(t, 0)];
    const int b = vertex_sphere[mesh_triangles(t, 1)];
    const int c = vertex_sphere[mesh_triangles(t, 2)];
    if (a != b && b != c && a != c) {
      std::array<int, 3> key{a, b, c};
      std::sort(key.begin(), key.end());
      sorted_triangles.push_back(key);
      oriented.push_back({a, b, c});
    } else if (a != b || b != c) {
      const int u = a, v = (a != b) ? b : c;
      edges.emplace_back(std::min(u, v), std::max(u, v));
    }
  }
  // Keep each set of three spheres once, in the orientation of its first input triangle.
  std::vector<int> order(sorted_triangles.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int x, int y) { return sorted_triangles[x] < sorted_triangles[y]; });
  std::vector<std::array<int, 3>> kept;
  for (size_t i = 0; i < order.size(); ++i) {
    if (i > 0 && sorted_triangles[order[i]] == sorted_triangles[order[i - 1]]) continue;
    const auto& key = sorted_triangles[order[i]];
    kept.push_back(oriented[order[i]]);
    triangle_sides.emplace_back(key[0], key[1]);
    triangle_sides.emplace_back(key[0], key[2]);
    triangle_sides.emplace_back(key[1], key[2]);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::sort(triangle_sides.begin(), triangle_sides.end());
  std::vector<std::pair<int, int>> wire;
  std::set_difference(edges.begin(), edges.end(), triangle_sides.begin(), triangle_sides.end(),
                      std::back_inserter(wire));

  wire_edges.resize(static_cast<Eigen::Index>(wire.size()), 2);
  for (size_t e = 0; e < wire.size(); ++e) wire_edges.row(e) << wire[e].first, wire[e].second;
  triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t t = 0; t < kept.size(); ++t) triangles.row(t) << kept[t][0], kept[t][1], kept[t][2];
}

SphereMeshLevel extract_level(const CollapseHierarchy& hierarchy, int sphere_count) {
  const int n = hierarchy.leaf_count;
  if (sphere_count < hierarchy.min_spheres() || sphere_count > n) {
    throw InputError("cannot extract " + std::to_string(sphere_count) +
                     " spheres: this hierarchy has levels from " +
                     std::to_string(hierarchy.min_spheres()) + " to " + std::to_string(n) +
                     " spheres");
  }
  // The level after n - k collapses holds the nodes below `limit` whose parent is not.
  const int limit = n + (n - sphere_count);
  std::vector<int> representative(limit);
  SphereMeshLevel level;
  level.sphere_node.reserve(sphere_count);
  // Parents have larger ids than their children: a downward sweep sees a parent first.
  for (int node = limit - 1; node >= 0; --node) {
    const int parent = hierarchy.parent[node];
    if (parent < 0 || parent >= limit) {
      representative[node] = node;
      level.sphere_node.push_back(node);
    } else {
      representative[node] = representative[parent];
    }
  }
  std::sort(level.sphere_node.begin(), level.sphere_node.end());
  std::vector<int> sphere_of_node(limit, -1);
  for (int s = 0; s < sphere_count; ++s) sphere_of_node[level.sphere_node[s]] = s;

  level.vertex_sphere.resize(n);
  for (int i = 0; i < n; ++i) level.vertex_sphere[i] = sphere_of_node[representative[i]];
  SphereMesh& sm = level.sphere_mesh;
  sm.spheres.resize(sphere_count, 4);
  for (int s = 0; s < sphere_count; ++s) sm.spheres.row(s) = hierarchy.node_spheres.row(level.sphere_node[s]);
  induce_complex(hierarchy.mesh.triangles, level.vertex_sphere, sm.edges, sm.triangles);
  return level;
}

}  // namespace spheremesh
