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
#include <array>
#include <vector>

#include "spheremesh/sphere_mesh.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

// The signed distance to a sphere-mesh's union, built once for many queries; internal to the
// library (native/src/measure/sphere_mesh_distance.h), which the overloads below taking one
// are for.
class SphereMeshDistance;

struct BoundaryMesh {
  TriangleMesh mesh;       // closed, consistently oriented (normals outward), edge-manifold
  double cell_size = 0.0;  // grid spacing used, in the sphere-mesh's units
  // Per triangle when asked for (else empty): true if it bounds an enclosed void, empty space
  // of the union that no path from outside reaches through gaps a cell wide or more (the inner
  // wall of a hollow shell of slabs); false on the outer boundary, the part a viewer can see.
  // Walls of no thickness (slabs of radius-0 spheres) can join the two in `mesh`.
  std::vector<bool> on_enclosed_void;
  // With the voids marked (else empty): the grid of the flood fill (point (i, j, k) at
  // grid_origin + cell_size * (i, j, k), i in [0, grid_cells[0]], ...) and, per point in
  // x-major order, 1 when the exterior reaches it. Used by reaches_exterior.
  Eigen::Vector3d grid_origin = Eigen::Vector3d::Zero();
  std::array<int, 3> grid_cells{};
  std::vector<char> exterior_point;
};

/// `resolution`: grid cells along the longest side of the union's bounding box, in [2, 512] (kBoundaryResolutionRange)
/// (the cell size is that side / resolution). Throws InputError for a resolution out of range.
/// An empty sphere-mesh gives an empty mesh. Radius-0 primitives (zero volume) give nothing.
/// `mark_enclosed_voids` fills `on_enclosed_void` by a flood fill of the exterior over the grid
/// points (5 bytes per grid point, the distance evaluated near the surface only).
BoundaryMesh boundary_mesh(const SphereMeshDistance& distance, int resolution, bool mark_enclosed_voids = false);

/// One-off form: validates the sphere-mesh (InputError as validate_sphere_mesh), then as above.
BoundaryMesh boundary_mesh(const SphereMesh& sphere_mesh, int resolution, bool mark_enclosed_voids = false);

/// The triangles of `boundary` on enclosed voids (`on_enclosed_void` true) or on the outer
/// boundary (false), with only the vertices they use. Throws InputError unless the voids were
/// marked (boundary_mesh with mark_enclosed_voids).
TriangleMesh boundary_part(const BoundaryMesh& boundary, bool on_enclosed_void);

/// Whether `point` (outside the union) lies in the exterior that the void marking flooded: a
/// straight segment from it to a reached grid point of its cell misses the union (sphere
/// tracing, which never steps through a surface, however thin). Sound: true only with such a
/// path; false for points inside the union, in an enclosed void, outside the grid, or when no
/// segment is found clear within the trace's step budget. A point on the exterior side of a
/// wall of no thickness (a slab of radius-0 spheres, which `mesh` cannot hold) is exterior:
/// that wall is outer boundary. `distance` must be the one `boundary` was built from; throws
/// InputError unless the voids were marked.
bool reaches_exterior(const BoundaryMesh& boundary, const SphereMeshDistance& distance,
                      const Eigen::Vector3d& point);

}  // namespace spheremesh
