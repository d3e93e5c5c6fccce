#pragma once
// The paper's baseline (Table 1, "QEM"): Garland-Heckbert quadric edge collapse through
// OpenMesh's decimater, with its normal-flip veto.
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// Simplifies `mesh` (prepare it first: welded, oriented) by quadric-error edge collapses until
/// it has `vertex_count` vertices, or no legal collapse is left (then it stops above the target).
/// Faces a manifold halfedge structure cannot hold get their own copies of their corners, so
/// they stay in the result. Returns the simplified mesh, compacted. Throws InputError if
/// vertex_count < 4 or the mesh is invalid; a mesh already at or below the target is returned
/// unchanged.
TriangleMesh simplify_qem(const TriangleMesh& mesh, int vertex_count);

}  // namespace spheremesh
