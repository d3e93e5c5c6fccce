#pragma once
// The boundary of a sphere-mesh's union as a closed triangle mesh (the paper left this as
// future work): marching tetrahedra over the signed distance on a grid, evaluated only in a
// narrow band around the surface, with every vertex moved onto the exact surface along its
// grid edge.
//
// Accuracy: every vertex lies on the exact boundary (to 1e-5 cell sizes); a triangle spans at
// most one grid cell, so no point of the mesh is farther than one cell diagonal from the
// surface; on smooth parts the deviation is the chord sag, about cell² / (8 · radius). Features
// thinner than a cell may be missed. Measured figures are in docs/measurement.md.
#include "spheremesh/sphere_mesh.h"
#include "spheremesh/sphere_mesh_distance.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

struct BoundaryMesh {
  TriangleMesh mesh;       // closed, consistently oriented (normals outward), edge-manifold
  double cell_size = 0.0;  // grid spacing used, in the sphere-mesh's units
};

/// `resolution`: grid cells along the longest side of the union's bounding box, in [2, 2048]
/// (the cell size is that side / resolution). Throws InputError for a resolution out of range.
/// An empty sphere-mesh gives an empty mesh. Radius-0 primitives (zero volume) give nothing.
BoundaryMesh boundary_mesh(const SphereMeshDistance& distance, int resolution);

/// One-off form: validates the sphere-mesh (InputError as validate_sphere_mesh), then as above.
BoundaryMesh boundary_mesh(const SphereMesh& sphere_mesh, int resolution);

}  // namespace spheremesh
