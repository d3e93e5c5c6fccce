#pragma once
// An optional last fit of an extracted level against its input (not in the paper): the spheres
// (centres and radii) are moved to reduce the squared distance of the input's vertices to the
// union, by damped Gauss-Newton steps. The complex, the regions and the hierarchy are left as
// they are, so the hierarchy record and its refit are unaffected.
#include <vector>

#include "spheremesh/sphere_mesh.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

struct LevelRefinementOptions {
  int iterations = 8;  // Gauss-Newton steps (each accepted only if the objective decreases)
  // Weight of a pull of every sphere toward where the decimation put it, relative to its
  // region's area: Σ_s proximity · area_s · |Δs|². Keeps directions the input does not see
  // (a slab's sphere sliding in its plane) from drifting; 0 = none.
  double proximity = 0.3;
};

/// Objective: Σ_i a_i d_i², a_i the barycentric area of vertex i of `mesh`, d_i its signed
/// distance to the union of `sphere_mesh`. Each step linearises every d_i on its nearest
/// primitive (d = |p − c(λ)| − r(λ) at the nearest interpolated sphere, λ fixed), solves the
/// damped normal equations over the 4 #S unknowns, clamps every radius to [0, max(its radius,
/// 3/4 of its region's directional width)] and keeps the step only if the objective drops
/// (else the damping rises; at most 8 tries). The objective therefore never increases.
/// `vertex_sphere`: per vertex of `mesh`, its region's sphere (SphereMeshLevel::vertex_sphere).
/// The normal matrix is sparse (4×4 blocks for spheres sharing a primitive; one symbolic
/// analysis, a sparse LDLᵀ per try); distances are computed on all cores, sums in a fixed order,
/// so the result does not depend on the number of threads. Returns the final objective. Throws
/// InputError if the sizes disagree or the sphere-mesh is invalid.
double refine_level_spheres(const TriangleMesh& mesh, const std::vector<int>& vertex_sphere,
                            SphereMesh& sphere_mesh, const LevelRefinementOptions& options = {});

}  // namespace spheremesh
