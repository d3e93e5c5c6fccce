#pragma once
// The paper's baseline (Table 1, "QEM"): Garland-Heckbert quadric edge collapse through
// OpenMesh's decimater, with its normal-flip veto.
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// simplify_qem's result: the mesh, and what was done to the input's holes to reach it.
struct QemSimplification {
  TriangleMesh mesh;       // compacted
  int open_stop = 0;       // where the collapses stopped with the holes open, when that was
                           // above the target and holes were then closed; 0 otherwise
  int closed_holes = 0;    // boundary loops closed by triangles before decimating again
  int fill_triangles = 0;  // the triangles that closed them
  int unclosed_holes = 0;  // boundary loops left open (through a non-manifold or inconsistently
                           // oriented edge, or every diagonal already an edge)
};

/// Simplifies `mesh` (prepare it first: welded, oriented) by quadric-error edge collapses until
/// it has `vertex_count` vertices. OpenMesh's collapses never close a hole, so an open mesh can
/// stall above the target with every vertex on a hole (at least 3 per hole); then the input's
/// holes are closed by triangles (ear clipping, shortest new edge first; where holes touch at a
/// vertex each is followed through its own gap between the vertex's fans, so the vertex ends
/// manifold) and the closed surface is decimated from the start, the added triangles counting in
/// the quadrics and staying in the result. If it still stalls, the result has more vertices than
/// the target. Faces a manifold halfedge structure cannot hold get their own copies of their
/// corners, so they stay in the result. Throws InputError if vertex_count < 4 or the mesh is
/// invalid; a mesh already at or below the target is returned unchanged.
QemSimplification simplify_qem(const TriangleMesh& mesh, int vertex_count);

}  // namespace spheremesh
