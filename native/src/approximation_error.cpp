// Metro-style two-sided sampling of surface distances.
#include "spheremesh/approximation_error.h"

#include <algorithm>
#include <cmath>

#include "spheremesh/boundary_mesh.h"
#include "spheremesh/errors.h"
#include "spheremesh/sphere_mesh_distance.h"
#include "spheremesh/surface_sampling.h"
#include "spheremesh/triangle_mesh_distance.h"

namespace spheremesh {

namespace {

struct OneSided {
  double mean = 0.0;
  double max = 0.0;
};

// distance(p) at every row of `points`, in parallel (the queries are independent).
template <class DistanceToOther>
Eigen::VectorXd distances_at(const Vertices& points, const DistanceToOther& distance) {
  Eigen::VectorXd result(points.rows());
#pragma omp parallel for schedule(dynamic, 256)
  for (Eigen::Index p = 0; p < points.rows(); ++p) result[p] = distance(Eigen::Vector3d(points.row(p).transpose()));
  return result;
}

// Mean of distance(p) over the area samples of `surface`, max over those and its vertices.
// Sums run in a fixed order, so the figures do not depend on the number of threads.
template <class DistanceToOther>
OneSided measure_one_side(const TriangleMesh& surface, int sample_count, const DistanceToOther& distance) {
  const Eigen::VectorXd at_samples = distances_at(sample_surface(surface, sample_count), distance);
  OneSided result;
  result.mean = at_samples.sum() / std::max<Eigen::Index>(1, at_samples.size());
  result.max = at_samples.size() > 0 ? at_samples.maxCoeff() : 0.0;
  if (surface.vertices.rows() > 0) result.max = std::max(result.max, distances_at(surface.vertices, distance).maxCoeff());
  return result;
}

void check_sampled_surface(const TriangleMesh& mesh, const char* what, const ErrorSampling& sampling) {
  validate_mesh(mesh);
  if (sampling.samples < 1) throw InputError("the sample count must be at least 1");
  if (sample_surface(mesh, 1).rows() == 0) throw InputError(std::string(what) + " has no surface area");
}

ApproximationError combine(const TriangleMesh& input, const OneSided& forward, const OneSided& backward) {
  ApproximationError error;
  error.max_input_to_approximation = forward.max;
  error.max_approximation_to_input = backward.max;
  error.hausdorff = std::max(forward.max, backward.max);
  error.mean_input_to_approximation = forward.mean;
  error.mean_approximation_to_input = backward.mean;
  error.bounding_box_diagonal = bounding_box_diagonal(input.vertices);
  return error;
}

}  // namespace

ApproximationError measure_error(const TriangleMesh& input, const TriangleMesh& approximation,
                                 const ErrorSampling& sampling) {
  check_sampled_surface(input, "the input", sampling);
  check_sampled_surface(approximation, "the approximation", sampling);
  const TriangleMeshDistance to_input(input), to_approximation(approximation);
  const OneSided forward = measure_one_side(input, sampling.samples, [&](const Eigen::Vector3d& p) {
    return to_approximation.closest(p).distance;
  });
  const OneSided backward = measure_one_side(approximation, sampling.samples, [&](const Eigen::Vector3d& p) {
    return to_input.closest(p).distance;
  });
  return combine(input, forward, backward);
}

ApproximationError measure_error(const TriangleMesh& input, const SphereMesh& approximation,
                                 const ErrorSampling& sampling) {
  check_sampled_surface(input, "the input", sampling);
  const SphereMeshDistance to_union(approximation);
  if (to_union.primitives().empty()) throw InputError("the sphere-mesh has no sphere");
  const BoundaryMesh boundary = boundary_mesh(to_union, sampling.boundary_resolution);
  check_sampled_surface(boundary.mesh, "the sphere-mesh (all radii 0?)", sampling);
  const TriangleMeshDistance to_input(input), to_boundary(boundary.mesh);
  // Moves a point of the boundary mesh's chords onto the exact surface: the nearest
  // primitive's surface point, unless another primitive covers it (at a crease: then as is).
  const double on_surface = 1e-9 * boundary.cell_size;
  auto onto_exact_surface = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    const Eigen::Vector3d projected = to_union.closest(p).closest_point;
    return std::abs(to_union.signed_distance(projected)) <= on_surface ? projected : p;
  };
  const OneSided forward = measure_one_side(input, sampling.samples, [&](const Eigen::Vector3d& p) {
    const double signed_distance = to_union.signed_distance(p);
    if (signed_distance >= 0.0) return signed_distance;
    // Inside, -signed_distance is only a lower bound of the depth (SphereMeshDistance); the
    // distance to the boundary point found through the mesh is an upper bound, exact to
    // second order in that point's offset from the true nearest point.
    const Eigen::Vector3d nearest = onto_exact_surface(to_boundary.closest(p).closest_point);
    return std::max(-signed_distance, (nearest - p).norm());
  });
  const OneSided backward = measure_one_side(boundary.mesh, sampling.samples, [&](const Eigen::Vector3d& p) {
    return to_input.closest(onto_exact_surface(p)).distance;
  });
  return combine(input, forward, backward);
}

}  // namespace spheremesh
