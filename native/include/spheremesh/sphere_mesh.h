#pragma once
// A sphere-mesh (paper §2): spheres plus a simplicial complex over them. Its geometry is the
// union of the spheres, the round cones of its wire edges and the slabs of its triangles.
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

struct SphereMesh {
  Spheres spheres;      // #S x 4 (x, y, z, r), r >= 0
  Edges edges;          // #E x 2 wire edges: edges that belong to no triangle, i < j
  Triangles triangles;  // #T x 3, each set of three spheres once (a double-sided sheet too)
};

/// Throws InputError if a sphere is not finite or has a negative radius, an index is out of
/// range, a simplex repeats a sphere, or a wire edge lies in a triangle.
void validate_sphere_mesh(const SphereMesh& sphere_mesh);

}  // namespace spheremesh
