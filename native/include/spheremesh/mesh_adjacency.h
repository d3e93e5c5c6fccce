#pragma once
// Vertex adjacency of a triangle mesh in compressed rows (offsets + data), built in linear time
// with a counting sort; shared by the curvature, the decimation and the Laplacian.
#include <vector>

#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

struct MeshAdjacency {
  // Neighbours of vertex i: neighbours[neighbour_offsets[i] .. neighbour_offsets[i + 1]),
  // sorted, each once; edge_triangle_count[k] = number of triangles on the edge to neighbours[k].
  std::vector<int> neighbour_offsets;  // #V + 1
  std::vector<int> neighbours;
  std::vector<int> edge_triangle_count;
  // Triangles around vertex i: vertex_triangles[triangle_offsets[i] .. triangle_offsets[i + 1]).
  std::vector<int> triangle_offsets;  // #V + 1
  std::vector<int> vertex_triangles;
  // The same entries as 3 t + k, k the corner of triangle t that vertex i is.
  std::vector<int> vertex_corners;

  /// True when an edge at vertex i belongs to a single triangle.
  bool on_boundary(int i) const;
};

/// Adjacency of a validated mesh (see validate_mesh). Triangles with a repeated corner
/// contribute their distinct edges.
MeshAdjacency mesh_adjacency(const TriangleMesh& mesh);

}  // namespace spheremesh
