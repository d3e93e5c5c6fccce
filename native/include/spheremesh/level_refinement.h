#pragma once
// An optional last fit of an extracted level against its input (not in the paper): the spheres
// (centres and radii) are moved to reduce the squared distances between the input and the
// union (both ways), then the largest of them, by damped Gauss-Newton steps. The complex, the
// regions and the hierarchy are left as they are, so the hierarchy record and its refit are
// unaffected.
#include <vector>

#include "spheremesh/approximation_error.h"
#include "spheremesh/sphere_mesh.h"
#include "spheremesh/triangle_mesh.h"

namespace spheremesh {

struct LevelRefinementOptions {
  int iterations = 8;  // Gauss-Newton steps of each phase (each kept only if the objective decreases)
  // Weight of a pull of every sphere (x, y, z, r) toward where the decimation put it, relative
  // to its region's area: Σ_s proximity · area_s · |s − s_original|², part of the objective.
  // Keeps directions the input does not see (a slab's sphere sliding in its plane) from
  // drifting; 0 = none.
  double proximity = 0.01;
  // Weight β of the union → input term relative to the input → union term; 0 = none.
  double surface_weight = 1.0;
  // Scale σ of that term's robust loss, as a fraction of the input's bounding-box diagonal.
  double surface_scale = 0.01;
  // A sphere's radius may grow to this many times its region's directional width (or up to
  // its decimation radius, if that is larger). The decimation bounds radii by 0.75 W̃ because
  // a quadric cannot tell a big sphere touching a small patch from a fitting one (paper §3.1);
  // this fit measures the distances both ways, so it needs a bound only against runaway: loose
  // enough that it rarely binds, since the decimation's 0.75 keeps the spheres of thick parts
  // small and their slabs a hollow shell (docs/design.md, "Last fit of a level", Bounds).
  double radius_bound_factor = 3.0;
  // A sphere's centre stays within this many times the larger of its region's directional
  // width and its decimation radius of where the decimation put it, plus what its radius grew
  // (a sphere growing into a thick part may follow the skin inward). Without it, a sphere can
  // slide far along a thin part (a finger of the closed fist) and overhang there, which is
  // where the largest distances come from; a bound near 1 stops that while leaving the other
  // spheres room to settle (docs/design.md, "Last fit of a level", Bounds). Large values
  // (1e6) for none.
  double move_bound_factor = 1.25;
  // The peak rounds after the first phase: distances beyond peak_threshold × the largest at a
  // round's start pay peak_weight times the area they stand for on their excess, squared: the
  // first phase minimises mean distances, and these rounds then lower the largest one (the
  // Hausdorff distance) at little cost to the means (docs/design.md, "Peak rounds"). 0 = none.
  double peak_weight = 1000.0;
  double peak_threshold = 0.7;  // in (0, 1]
  // Judge the result once on every input vertex and the union's outer boundary, as the measure
  // judges it (H, M12, M21), against the decimation's spheres: it is kept only if no worse on
  // any of the three, else the first phase's result if that is, else the decimation's spheres.
  // false: the objective's result, whatever the measure says (for testing the terms alone).
  bool no_worse_than_decimation = true;
  // Grid cells along the union's longest side of the surface that the peak rounds sample and the
  // judgement measures: the measure's default (ErrorSampling::boundary_resolution, `spheremesh
  // evaluate --resolution`), so that a result is judged as the measure judges it; which gaps of
  // the union are open depends on the grid. Lower is cheaper and may judge otherwise. In [2, 512].
  int surface_resolution = ErrorSampling{}.boundary_resolution;
};

/// Objective, in the input's units:
///   Σ_i a_i d_i²  +  β Σ_j b_j σ² log(1 + e_j²/σ²)  +  the proximity pull,
/// over the fit's input points i: the vertices of `mesh` (a_i the barycentric area), or, past
/// 8192 vertices, 8192 area-uniform samples of it (a_i an equal share of the area), so that the
/// fit's cost does not grow with the input; d_i the signed distance to the union of
/// `sphere_mesh`; e_j the distance to `mesh` of sample j of the union's boundary and b_j the
/// area it stands for. The samples are taken on every sphere's surface, every edge's lateral
/// cone and every triangle's two tangent faces (about 20000 in all), kept where no other
/// primitive covers them, unless a sample lies on one side of the input and faces the other
/// way ((u·n)(u·N) < 0, u from its nearest input point, N that triangle's normal: the inner
/// wall of a hollow shell or of a crevice, which that input point is not the surface of).
/// Each step linearises every d_i on its nearest primitive (at the nearest interpolated
/// sphere, λ fixed) and every e_j at its point Σ λ_k (c_k + r_k n) (n fixed: the boundary's
/// normal velocity is exact), solves the damped normal equations over the 4 #S unknowns,
/// clamps every radius to [0, max(its radius, radius_bound_factor × its region's directional
/// width)] and every centre's move from the start to move_bound_factor × max(that width, its
/// radius) plus the radius's growth (along the move), and keeps the step only if the objective
/// drops (else the damping rises; at most 8 tries). The objective therefore never increases.
/// Then, unless peak_weight is 0, two rounds of `iterations` steps each add the peak term
///   peak_weight · Σ_k w_k max(0, |ρ_k| − τ)²,  τ = peak_threshold · max_k |ρ_k| at its start,
/// over the fit's points (with the vertices, also 7 points inside every input triangle, w_k a
/// seventh of its area, searched only where every corner's distance plus the way to it exceeds
/// τ) and samples of the union's boundary seen from outside, taken once, around the
/// decimation's spheres, and moved with the spheres (the vertices of its boundary mesh on a
/// 64-cell grid, and the fixed layout's samples that reach the exterior of that grid's flood
/// fill: the walls of enclosed voids, which the measure fills, do not count), so that the
/// largest distances, which the squared and robust terms trade against the means, fall. The
/// result is the round whose spheres had the smallest max_k |ρ_k| (the first phase's if no
/// round lowered it). Last, unless no_worse_than_decimation is false, that result is judged
/// against the decimation's spheres on every input vertex (see the option).
/// `vertex_sphere`: per vertex of `mesh`, its region's sphere (SphereMeshLevel::vertex_sphere).
/// The normal matrix is sparse (4×4 blocks for spheres sharing a primitive; one symbolic
/// analysis, a sparse LDLᵀ per try); distances are computed on all cores, sums in a fixed order,
/// so the result does not depend on the number of threads. Returns the kept spheres' objective
/// (with the kept round's peak term, if there were rounds and it was kept). Throws InputError if the sizes disagree, an
/// option is out of range or the sphere-mesh is invalid.
double refine_level_spheres(const TriangleMesh& mesh, const std::vector<int>& vertex_sphere,
                            SphereMesh& sphere_mesh, const LevelRefinementOptions& options = {});

}  // namespace spheremesh
