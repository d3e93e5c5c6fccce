#pragma once
// Per-vertex ingredients of the metric: importance kernel, quadrics and width intervals of
// each vertex's barycentric cell. Used by the decimation and, on new positions, by the refit.
#include <vector>

#include <Eigen/Core>

#include "spheremesh/directional_width.h"
#include "spheremesh/mesh_adjacency.h"
#include "spheremesh/sphere_quadric.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// Per vertex kappa1^2 + kappa2^2 = 4H^2 - 2K (clamped at 0), from the cotangent mean curvature
/// normal and the angle defect over barycentric areas (against pi on the boundary, which
/// `adjacency` tells), in units of 1/length^2. #V entries.
Eigen::VectorXd curvature_energy(const TriangleMesh& mesh, const MeshAdjacency& adjacency);

/// K_sigma = 1 + sigma * bbd^2 * (kappa1^2 + kappa2^2) per vertex (paper §3.2), at most
/// kImportanceRange's top (option_limits.h); all 1 for sigma 0.
Eigen::VectorXd importance_kernel(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                  double sigma);

/// A triangle's supporting plane, as each of its corners' quadrics uses it (plain doubles: the
/// library's SIMD kernels read it as an array).
struct TrianglePlane {
  double normal[4] = {0, 0, 0, 1};  // unit normal n, then 1: the SQEM's (n, 1)
  double offset = 0.0;              // n . centroid
  // Per corner k, w_{k,t}: the integral of the importance over corner k's cell within t
  // (area/3 for importance 1); all 0 for a triangle of zero area.
  double corner_weight[3] = {0, 0, 0};
};
/// Fills `planes` (resized to #F, reusing its storage) in parallel; `importance` has #V entries.
void triangle_planes(const TriangleMesh& mesh, const Eigen::VectorXd& importance,
                     std::vector<TrianglePlane>& planes);

/// Q_i = sum over incident triangles t of w_{i,t} Q_t, w_{i,t} = integral of the importance over
/// cell_i within t (area/3 for importance 1), plus `point_pull * w_i * |q - x_i|^2` (w_i the
/// cell's total weight) which keeps tube fits well posed. Zero-area triangles add nothing.
/// `adjacency` and `planes` are the mesh's (planes made with the importance wanted).
SphereQuadric vertex_quadric(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                             const std::vector<TrianglePlane>& planes, double point_pull, int i);
/// vertex_quadric of every vertex, in parallel. Returns #V quadrics.
std::vector<SphereQuadric> vertex_quadrics(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                           const Eigen::VectorXd& importance, double point_pull);

/// Per-vertex projections on the width directions (x . k_j as floats), the ingredient of
/// vertex_width.
using WidthProjections = std::vector<std::array<float, kWidthDirectionCount>>;
/// Fills `projections` (resized to #V, reusing its storage) in parallel.
void width_projections(const Vertices& vertices, WidthProjections& projections);

/// Width intervals of vertex i's barycentric cell (the vertex, the midpoints of its edges, the
/// centroids of its triangles), from the vertices' projections.
WidthIntervals vertex_width(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                            const WidthProjections& projections, int i);
/// vertex_width of every vertex, in parallel. Returns #V interval sets.
std::vector<WidthIntervals> vertex_widths(const TriangleMesh& mesh, const MeshAdjacency& adjacency);

}  // namespace spheremesh
