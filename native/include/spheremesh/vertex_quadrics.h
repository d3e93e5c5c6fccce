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

/// K_sigma = 1 + sigma * bbd^2 * (kappa1^2 + kappa2^2) per vertex (paper §3.2); all 1 for sigma 0.
Eigen::VectorXd importance_kernel(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                  double sigma);

/// Q_i = sum over incident triangles t of w_{i,t} Q_t, w_{i,t} = integral of the importance over
/// cell_i within t (area/3 for importance 1), plus `point_pull * w_i * |q - x_i|^2` (w_i the
/// cell's total weight) which keeps tube fits well posed. Zero-area triangles add nothing.
/// `importance` has #V entries. Returns #V quadrics.
std::vector<SphereQuadric> vertex_quadrics(const TriangleMesh& mesh,
                                           const Eigen::VectorXd& importance, double point_pull);
/// The same into `quadrics` (resized to #V), reusing its storage: repeated calls on meshes of
/// one size allocate nothing (fresh pages are costly; see HierarchyRefitter).
void vertex_quadrics(const TriangleMesh& mesh, const Eigen::VectorXd& importance,
                     double point_pull, std::vector<SphereQuadric>& quadrics);

/// Width intervals of each vertex's barycentric cell (vertex, edge midpoints, triangle
/// centroids). Returns #V interval sets.
std::vector<WidthIntervals> vertex_widths(const TriangleMesh& mesh);

/// Per-vertex projections on the width directions: scratch space for vertex_widths.
using WidthProjections = std::vector<std::array<float, kWidthDirectionCount>>;
/// The same into `widths` (resized to #V), reusing its storage and `projections`', with the
/// mesh's adjacency (vertex -> triangles) given; in parallel over vertices.
void vertex_widths(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                   std::vector<WidthIntervals>& widths, WidthProjections& projections);

}  // namespace spheremesh
