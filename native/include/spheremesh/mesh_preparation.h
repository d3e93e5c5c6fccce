#pragma once
// Turns a raw, possibly flawed triangle soup into the clean indexed mesh the engine works on.
#include <string>
#include <vector>

#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// What prepare_mesh found and did, for --stats and for warnings in the UI.
struct MeshReport {
  int welded_vertices = 0;         // vertices merged into an earlier one at the same position
  int unreferenced_vertices = 0;   // vertices no triangle uses (dropped)
  int degenerate_triangles = 0;    // triangles with a repeated corner (dropped)
  int duplicate_triangles = 0;     // same corners and orientation as an earlier one (dropped)
  int zero_area_triangles = 0;     // kept: they carry no weight in the metric
  int components = 0;              // edge-connected components
  int boundary_edges = 0;          // edges with one triangle
  int nonmanifold_edges = 0;       // edges with more than two triangles
  int reoriented_triangles = 0;    // flipped to agree with their neighbours
  int inverted_components = 0;     // closed components found inside out (negative volume), flipped

  /// One line per non-zero finding, empty when the mesh was clean.
  std::string summary() const;
};

struct PreparedMesh {
  TriangleMesh mesh;                 // welded, compact, consistently and outward oriented
  std::vector<int> prepared_vertex;  // per input vertex: its prepared vertex, -1 if dropped
  MeshReport report;
};

/// Cleans `input`: welds vertices at identical positions, drops unreferenced vertices and
/// degenerate or repeated triangles, orients each component consistently (where its edges are
/// manifold) and flips closed components of negative signed volume. Throws InputError when a
/// coordinate is not finite, an index is out of range, or no usable triangle remains.
PreparedMesh prepare_mesh(const TriangleMesh& input);

}  // namespace spheremesh
