#include "measure/measured_union.h"

#include <cmath>

namespace spheremesh {

MeasuredUnion::MeasuredUnion(const SphereMeshDistance& to_union, int resolution)
    : to_union_(to_union),
      boundary_(boundary_mesh(to_union, resolution, /*mark_enclosed_voids=*/true)),
      to_outer_(boundary_part(boundary_, false)),
      to_voids_(boundary_part(boundary_, true)) {}

Eigen::Vector3d MeasuredUnion::onto_exact_surface(const Eigen::Vector3d& point) const {
  const double on_surface = 1e-9 * boundary_.cell_size;
  const Eigen::Vector3d projected = to_union_.closest(point).closest_point;
  return std::abs(to_union_.signed_distance(projected)) <= on_surface ? projected : point;
}

double MeasuredUnion::distance_from(const Eigen::Vector3d& point) const {
  const double signed_distance = to_union_.signed_distance(point);
  // Outside the union, unless in a void (a void's wall is nearer than the outer boundary): exact.
  if (signed_distance >= 0.0 &&
      (voids().triangles.rows() == 0 || to_voids_.closest(point, to_outer_.closest(point).distance).triangle < 0))
    return signed_distance;
  if (signed_distance > 0.0) {
    // Walls of no thickness (slabs of radius-0 spheres) are outer boundary that the boundary
    // mesh cannot hold: exact again if the point is in the exterior after all, or if the
    // exterior lies just beyond its nearest point of the union (then that point, at the
    // signed distance, is on the outer boundary, which is no nearer than the union).
    if (reaches_exterior(boundary_, to_union_, point)) return signed_distance;
    const Eigen::Vector3d nearest = to_union_.closest(point).closest_point;
    const Eigen::Vector3d beyond = nearest + (1e-5 * boundary_.cell_size / signed_distance) * (nearest - point);
    if (reaches_exterior(boundary_, to_union_, beyond)) return signed_distance;
  }
  const Eigen::Vector3d nearest = onto_exact_surface(to_outer_.closest(point).closest_point);
  return std::max(std::abs(signed_distance), (nearest - point).norm());
}

}  // namespace spheremesh
