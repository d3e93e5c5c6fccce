#pragma once
// Deterministic, area-uniform point samples on a triangle mesh, for measuring distances
// between surfaces (Metro-style: means over area samples, maxima over those and the vertices).
#include <vector>

#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// `sample_count` points spread over the mesh in proportion to area: systematic sampling of
/// the cumulative area (triangle t gets floor or ceil of count · area_t / total area points),
/// placed inside each triangle by the R2 low-discrepancy sequence. The same mesh and count give
/// the same points. Returns #samples x 3 (fewer than asked only when the total area is 0: then
/// none). Throws InputError if sample_count < 0; validate the mesh first.
Vertices sample_surface(const TriangleMesh& mesh, int sample_count);

/// As above; `sample_triangle` receives each sample's triangle (resized to #samples).
Vertices sample_surface(const TriangleMesh& mesh, int sample_count, std::vector<int>& sample_triangle);

}  // namespace spheremesh
