#pragma once
// The per-vertex ingredients of the metric (vertex_quadrics.h), and sphere fits four at a time,
// as kernels behind plain pointers, so that the same source (leaf_kernels.inl) is compiled three
// times: for the baseline x86-64 target, for AVX2, where the 33 width lanes fit in registers,
// and for AVX-512, where they take half as many. All are built without FMA contraction, so they
// give the same bits and the decimation and a refit agree whichever one runs. Private to the
// library.

#include <vector>

#include "simd/sphere_fit_conditioning.h"

namespace spheremesh {

/// A triangle mesh and its vertex adjacency (MeshAdjacency's arrays), read-only.
struct LeafMeshView {
  const double* vertices;  // #V x 3, row-major
  const int* triangles;    // #F x 3, row-major
  const int* neighbour_offsets;
  const int* neighbours;
  const int* triangle_offsets;
  const int* vertex_corners;  // MeshAdjacency::vertex_corners: 3 t + k
};

/// Per triangle (TrianglePlane's layout): n0 n1 n2 1, offset n . centroid, 3 corner weights.
constexpr int kPlaneDoubles = 8;

/// Four independent fit_sphere() problems side by side: lane k of every array is problem k.
struct alignas(32) FitLanes {
  double a[10][4], b[4][4], c[4];  // SphereQuadric's
  double max_radius[4];
  double u[3][4], v[3][4];  // the merged pair's centres
};

/// Lane `to` of `lanes` made a copy of lane `from`: a batch of fewer than four problems fills
/// its spare lanes so (their answers are dropped).
inline void copy_lane(FitLanes& lanes, int from, int to) {
  for (auto& row : lanes.a) row[to] = row[from];
  for (auto& row : lanes.b) row[to] = row[from];
  lanes.c[to] = lanes.c[from];
  lanes.max_radius[to] = lanes.max_radius[from];
  for (int e = 0; e < 3; ++e) {
    lanes.u[e][to] = lanes.u[e][from];
    lanes.v[e][to] = lanes.v[e][from];
  }
}

/// Four of the decimation's pair fits side by side: lane k fits the sum of two nodes' quadrics
/// (SphereQuadric's 15 doubles each) between their centres (3 doubles each), knowing a floor of
/// its radius bound.
struct PairFitLanes {
  const double* first_quadric[4];
  const double* second_quadric[4];
  const double* first_centre[4];
  const double* second_centre[4];
  double radius_floor[4];
};

struct LeafKernels {
  /// Planes (TrianglePlane's layout, kPlaneDoubles each) of triangles [begin, end) of
  /// `triangles` (3 corners each) over `vertices` (3 doubles each). `corner_importance` has 3
  /// per triangle: corner_importance_of() of its corners, in corner order.
  void (*planes)(const double* vertices, const int* triangles, const double* corner_importance,
                 int begin, int end, double* planes);
  /// Projections of vertices [begin, end) on the 33 width directions into `projections`
  /// (33 floats per vertex).
  void (*projections)(const double* vertices, int begin, int end, float* projections);
  /// Width intervals (33 lows, 33 highs) of vertex i's barycentric cell.
  void (*cell_intervals)(const LeafMeshView& mesh, const float* projections, int i, float* low,
                         float* high);
  /// Per triangle of [begin, end) of `triangles`: its centroid's 33 projections, the average of
  /// its corners' as cell_intervals computes it, into `centroids` (33 floats per triangle).
  void (*centroid_projections)(const float* projections, const int* triangles, int begin, int end,
                               float* centroids);
  /// cell_intervals with the triangles' centroid projections read from `centroids` (made by
  /// centroid_projections for mesh.triangles) instead of computed at each of their corners:
  /// the same bits, a third of the additions when every vertex's cell is wanted.
  void (*cell_intervals_from_centroids)(const LeafMeshView& mesh, const float* projections,
                                        const float* centroids, int i, float* low, float* high);
  /// Merges the intervals (low, high) with (other_low, other_high), in place, and returns the
  /// width of the result as WidthIntervals::width() does (one pass, no reload: the refit
  /// merges intervals it has just written).
  double (*merge_intervals)(float* low, float* high, const float* other_low, const float* other_high);
  /// The width merge_intervals would return, without writing the merge (the decimation scores
  /// many pairs for each one it merges).
  double (*merged_width)(const float* low, const float* high, const float* other_low, const float* other_high);
  /// The SQEM of vertex i's cell: 15 doubles in SphereQuadric's order (a, b, c).
  void (*cell_quadric)(const LeafMeshView& mesh, const double* planes, double point_pull, int i,
                       double* quadric);
  /// fit_sphere() of the four lanes where its answer is the free optimum or the optimum with
  /// the radius clamped to a bound (nearly all merges): spheres[4 k .. 4 k + 3] = lane k's
  /// x y z r, bit for bit. Returns the mask of the lanes it settled (bit k for lane k); the
  /// others need fit_sphere() itself.
  int (*fit_spheres)(const FitLanes& lanes, double* spheres);
  /// fit_sphere_with_bound_floor() of the four lanes where the floor settles it: the free
  /// optimum with its radius within the floor, or with a negative radius clamped to 0 (a larger
  /// bound changes neither). spheres[4 k .. 4 k + 3] and costs[k] are lane k's, bit for bit.
  /// Returns the mask of the lanes it settled; the others need fit_sphere_with_bound_floor().
  int (*fit_pairs)(const PairFitLanes& lanes, double* spheres, double* costs);
};

namespace baseline_kernel {
extern const LeafKernels leaf_kernels;
}
namespace avx2_kernel {
/// Usable only when avx2_leaf_kernels_built (the compiler could target AVX2).
extern const LeafKernels leaf_kernels;
extern const bool leaf_kernels_built;
}
namespace avx512_kernel {
/// Usable only when leaf_kernels_built and the processor has AVX-512 F, VL, DQ and BW.
extern const LeafKernels leaf_kernels;
extern const bool leaf_kernels_built;
}

/// The importance part of a corner's weight, 11/18 K_own + 7/36 (K_next + K_previous): the
/// exact integral over the corner's cell of an importance linear on the triangle (docs/design.md),
/// per sixth of the triangle's double area. Fixed for a hierarchy, so a refit computes it once.
inline double corner_importance_of(double own, double next, double previous) {
  return 11.0 / 18.0 * own + 7.0 / 36.0 * (next + previous);
}

/// The 33 width directions (directional_width.h), 3 doubles each.
const double* width_direction_table();

/// The widest of the builds below that this processor runs: AVX-512, AVX2 or the baseline.
const LeafKernels& leaf_kernels();
/// Every build this processor runs, the baseline first (they all give the same bits).
std::vector<const LeafKernels*> runnable_leaf_kernels();

}  // namespace spheremesh
