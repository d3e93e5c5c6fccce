#pragma once
// Skinning weights of a sphere-mesh level (docs/skinning.md): every control primitive (sphere,
// wire edge, triangle) gets a weight field over the mesh by a screened Poisson diffusion of its
// region's indicator,
//   (L + lambda M) w_j = lambda M p_j,   lambda = 1 / (spread * bbd)^2,
// L the cotangent Laplacian (positive semi-definite), M the lumped mass (barycentric areas),
// bbd the mesh's bounding-box diagonal. The left side depends on the mesh only: SkinningSolver
// factors it once and serves every primitive of every level.
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "spheremesh/collapse_hierarchy.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

/// Control primitives of a level are numbered spheres first, then wire edges, then triangles:
/// primitive j < #S is sphere j, #S <= j < #S + #E is edge j - #S, the rest are triangles.
int control_primitive_count(const SphereMesh& sphere_mesh);

/// Per mesh vertex, the control primitive whose geometry (sphere, round cone, slab) is closest
/// to it among the vertex's own sphere (level.vertex_sphere) and the wire edges and triangles
/// incident to that sphere. Ties (within 1e-9 of the bbox diagonal) go to the sphere, then to
/// edges before triangles, so a sphere owns the joint and cap zones around it and an edge or
/// triangle the span between its spheres. `vertices` (#V x 3) is the shape the level was fitted to. #V entries.
/// Throws InputError when vertex_sphere's size differs from #V or indexes outside the level, or
/// the level's sphere-mesh is invalid (validate_sphere_mesh).
std::vector<int> closest_control_primitives(const Vertices& vertices,
                                            const SphereMeshLevel& level);

/// Cotangent Laplacian, #V x #V, positive semi-definite: L_ij = -(cot a_ij + cot b_ij) / 2,
/// L_ii = -sum_j L_ij, so L * 1 = 0. Triangles of (relative) zero area add nothing. Scale-free.
Eigen::SparseMatrix<double> cotangent_laplacian(const TriangleMesh& mesh);

/// Lumped (barycentric) mass: a third of the area of each incident triangle, #V entries, in
/// squared input units. Vertices with no area (of no triangle, or of slivers only) get a tiny
/// positive floor, 1e-8 of the mean (of the squared bbox diagonal when the mesh has no area),
/// so that L + lambda M stays positive definite.
Eigen::VectorXd lumped_mass(const TriangleMesh& mesh);

/// Sparse skinning weights: row i lists vertex i's strongest influences, strongest first.
/// Unused slots (a vertex with fewer non-zero influences than columns) hold index -1, weight 0.
/// Every row's weights are >= 0 and sum to 1.
struct SkinningWeights {
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> primitives;  // #V x K
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> weights;  // #V x K
};

/// Default diffusion length, as a fraction of the bounding-box diagonal.
constexpr double kDefaultSpread = 0.02;

/// Factors (L + lambda M) of one mesh once; weights() then costs only solves, for any level.
///
/// `spread` says how far weights spread: beyond the edge of a primitive's region its weight
/// decays roughly like exp(-d / (spread * bbd)), d the geodesic distance. Small values give
/// sharp, rigid-looking joints; large ones soft, rubbery blends. Scale- and translation-free.
class SkinningSolver {
 public:
  /// `mesh`: #V x 3 vertices (any units), #F x 3 triangles. Several connected components are
  /// fine (each must own primitives for its weights to be meaningful), and so are vertices
  /// that carry no area: a mesh without area (collinear) gives each vertex weight 1 on its
  /// closest primitive. Throws InputError on an invalid mesh, a mesh without triangles, one
  /// too small or large for doubles (a single point, or coordinates beyond about 1e77), or a
  /// spread outside kSpreadRange (option_limits.h).
  explicit SkinningSolver(const TriangleMesh& mesh, double spread = kDefaultSpread);
  ~SkinningSolver();
  SkinningSolver(SkinningSolver&&) noexcept;
  SkinningSolver& operator=(SkinningSolver&&) noexcept;

  int vertex_count() const { return static_cast<int>(mass_.size()); }
  double spread() const { return spread_; }

  /// Weights of every control primitive of `level` (numbered as in control_primitive_count),
  /// each vertex's `max_influences` strongest kept and renormalised; 0 keeps all (K = #P).
  /// `vertices` is the shape the level was fitted to, used only to pick each vertex's closest
  /// primitive (the diffusion uses the factored mesh). Throws InputError on mismatched sizes,
  /// an invalid sphere-mesh (validate_sphere_mesh) or a negative max_influences.
  SkinningWeights weights(const SphereMeshLevel& level, const Vertices& vertices,
                          int max_influences = 4) const;

  /// The full weight fields from a given assignment: column j solves the system for the
  /// indicator of {i : closest_primitive[i] == j}. #V x primitive_count, column-major,
  /// unclamped (tiny negatives from obtuse triangles are left for the caller to clamp).
  /// Throws InputError unless closest_primitive has #V entries in [0, primitive_count).
  Eigen::MatrixXd solve_indicators(const std::vector<int>& closest_primitive,
                                   int primitive_count) const;

 private:
  struct Factorization;
  double spread_ = kDefaultSpread;
  Eigen::VectorXd mass_;          // lambda * M, the right side's diagonal
  std::unique_ptr<Factorization> factorization_;
};

/// One-off convenience: SkinningSolver(mesh, spread).weights(level, mesh.vertices, K).
SkinningWeights skinning_weights(const TriangleMesh& mesh, const SphereMeshLevel& level,
                                 int max_influences = 4, double spread = kDefaultSpread);

}  // namespace spheremesh
