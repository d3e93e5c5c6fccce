#pragma once
// The paper's measures (Table 1): Hausdorff distance and the two mean distances between an
// input surface and its approximation, a triangle mesh (e.g. the QEM baseline) or a sphere-mesh.
#include "spheremesh/sphere_mesh.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// How densely the surfaces are sampled.
struct ErrorSampling {
  int samples = 200000;            // area-uniform samples on each surface (plus its vertices)
  int boundary_resolution = 128;   // grid cells along the longest side for a sphere-mesh's boundary
};

/// Distances in the input's units. Means are over the area samples (area-weighted means over
/// the surface). Maxima are over the area samples and the vertices, then refined: the
/// triangles around the worst points are split 1-to-4, most promising piece first (the
/// distance is 1-Lipschitz), until no piece can gain more than 1e-6 of the diagonal or 32768
/// evaluations are spent. A maximum inside a triangle (possible: the union is not convex) is so
/// found wherever the samples fall, and does not depend on the sample count.
struct ApproximationError {
  double hausdorff = 0.0;                    // max of the two one-sided maxima
  double max_input_to_approximation = 0.0;
  double max_approximation_to_input = 0.0;
  double mean_input_to_approximation = 0.0;  // M12
  double mean_approximation_to_input = 0.0;  // M21
  double bounding_box_diagonal = 0.0;        // of the input, the unit of the paper's percentages
  // Sphere-meshes only: the part of the union's boundary on enclosed voids (not measured above)
  // as a fraction of its area, and the farthest of its boundary-mesh vertices from the input.
  double enclosed_void_area_fraction = 0.0;
  double max_enclosed_void_to_input = 0.0;
};

/// Input and approximation: triangle soups (validated; InputError if either has no area or
/// sampling.samples < 1). Point-to-surface distances are exact (point-triangle through an AABB
/// tree); only the sampling limits the accuracy.
ApproximationError measure_error(const TriangleMesh& input, const TriangleMesh& approximation,
                                 const ErrorSampling& sampling = {});

/// The approximation is the union of its spheres, round cones and slabs with its enclosed voids
/// filled (a hollow shell of slabs counts as solid), and its surface the union's outer boundary:
/// the boundary mesh (boundary_mesh.h at sampling.boundary_resolution, vertices on the exact
/// boundary) without the triangles on enclosed voids. Input → approximation: the exact
/// distance for input points outside the union and its voids; for points inside, the distance
/// to the outer boundary mesh. Approximation → input: samples of the outer boundary mesh moved
/// onto the exact surface (not its vertices: arbitrary grid crossings, left to the
/// refinement). The voids' share and farthest point are reported apart. InputError for an
/// empty sphere-mesh.
ApproximationError measure_error(const TriangleMesh& input, const SphereMesh& approximation,
                                 const ErrorSampling& sampling = {});

}  // namespace spheremesh
