#pragma once
// A sphere-mesh's surface as the measure sees it (approximation_error.h): the outer boundary of
// the union with its enclosed voids filled, from the boundary mesh at one grid resolution. The
// measure and the last fit's judgement (fit/level_refinement.cpp) both use it, so that a fit is
// kept or refused by the same distances that `spheremesh evaluate` reports.
#include <Eigen/Core>

#include "measure/sphere_mesh_distance.h"
#include "measure/triangle_mesh_distance.h"
#include "spheremesh/boundary_mesh.h"

namespace spheremesh {

class MeasuredUnion {
 public:
  // Builds the boundary mesh of `to_union` at `resolution` (kBoundaryResolutionRange) with its
  // voids marked. `to_union` must outlive this object.
  MeasuredUnion(const SphereMeshDistance& to_union, int resolution);

  // The distance from a point of the input to the surface: exact outside the union and its voids;
  // inside, the larger of |signed distance| (a lower bound) and the distance to the outer
  // boundary mesh's nearest point moved onto the exact surface (an upper bound, exact to second
  // order). Thread-safe.
  double distance_from(const Eigen::Vector3d& point) const;
  // A point of the boundary mesh's chords moved onto the exact surface: the nearest primitive's
  // surface point, unless another primitive covers it (at a crease: then as is). Thread-safe.
  Eigen::Vector3d onto_exact_surface(const Eigen::Vector3d& point) const;

  const BoundaryMesh& boundary() const { return boundary_; }
  const TriangleMesh& outer() const { return to_outer_.mesh(); }  // what is measured
  const TriangleMesh& voids() const { return to_voids_.mesh(); }  // the walls of the enclosed voids

 private:
  const SphereMeshDistance& to_union_;
  const BoundaryMesh boundary_;
  const TriangleMeshDistance to_outer_, to_voids_;  // over the two parts of the boundary mesh
};

}  // namespace spheremesh
